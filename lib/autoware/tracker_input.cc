#include "autoware/tracker_input.h"

#include <algorithm>
#include <unordered_set>

#include "autoware/object_uuid.h"
#include "core/validation_limits.h"

namespace roadcast::autoware {

TrackerInput::TrackerInput(const config::AutowareInputConfig& config)
    : map_frame_(config.map_frame()), source_id_(config.tracker().source_id()), validator_(core::clear_road_limits(config.validation())) {}

core::StageResult<TrackedFrame> TrackerInput::process(const TrackedObjects& objects) {
  core::StageResult<TrackedFrame> r;
  core::Expected<TrackedFrame> tracked = to_tracked_frame(objects, map_frame_, next_sequence_);
  if (!tracked) {
    r.refuse(core::RejectReason::kMalformedSample, tracked.error());
    return r;
  }
  r.validation = validator_.validate(tracked->frame);
  // A clear road is published; a road whose every object was refused is not claimed clear.
  if (tracked->frame.agents.empty() && !objects.objects.empty()) r.validation.frame_accepted = false;
  if (!r.validation.frame_accepted) return r;
  // The identities of the agents the validator kept, in their order.
  std::unordered_set<core::AgentId> kept;
  for (const core::Agent& a : tracked->frame.agents) kept.insert(a.id);
  std::vector<TrackerIdentity> identity;
  identity.reserve(kept.size());
  for (const TrackerIdentity& i : tracked->identity) {
    if (kept.count(agent_id_of(i.uuid)) > 0) identity.push_back(i);
  }
  tracked->identity = std::move(identity);
  ++next_sequence_;
  r.output = std::move(*tracked);
  return r;
}

}  // namespace roadcast::autoware

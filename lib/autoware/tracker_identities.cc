#include "autoware/tracker_identities.h"

namespace roadcast::autoware {

TrackerIdentities::TrackerIdentities(std::size_t max_frames, std::int64_t max_wait_ns, core::ReceiverClock clock)
    : clock_(std::move(clock)), frames_(max_frames, max_wait_ns) {}

void TrackerIdentities::add(const std::string& source_id, const TrackedFrame& tracked) {
  std::optional<core::PendingFrames<Key, ByAgent>::Entry> let_go;
  ByAgent& by_agent = frames_.entry({source_id, tracked.frame.stamp_ns}, clock_(), let_go)->value.parts;
  by_agent.clear();  // a second message of one stamp replaces the first
  for (std::size_t i = 0; i < tracked.frame.agents.size(); ++i) by_agent[tracked.frame.agents[i].id] = tracked.identity[i];
}

TrackerIdentities::ByAgent TrackerIdentities::take(const std::string& source_id, std::int64_t stamp_ns) {
  const auto it = frames_.find({source_id, stamp_ns});
  if (it == frames_.end()) return {};
  return std::move(frames_.take(it).value.parts);
}

std::size_t TrackerIdentities::expire() { return frames_.take_due(clock_()).size(); }

}  // namespace roadcast::autoware

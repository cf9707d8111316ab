// What Autoware's tracker said of each object of its recent messages that RoadCast hands back
// unchanged: roadcast-autoware keeps it from the tracker's TrackedObjects until the frame made of
// the same message (same source, same stamp) has its forecasts, and its PredictedObjects then
// carry the tracker's UUID, classification, shape and existence probability. Bounded by count (a
// further message lets go of the oldest) and by the receiver's clock (a message kept for max_wait
// is let go), never by the stamps the tracker sends.
#pragma once

#include <cstdint>
#include <string>
#include <tuple>
#include <unordered_map>

#include "autoware/tracked_frame.h"
#include "core/pending_frames.h"
#include "core/receiver_clock.h"

namespace roadcast::autoware {

class TrackerIdentities {
 public:
  using ByAgent = std::unordered_map<core::AgentId, TrackerIdentity>;

  TrackerIdentities(std::size_t max_frames, std::int64_t max_wait_ns, core::ReceiverClock clock = core::steady_now_ns);

  // The identities of a tracker's frame, as `source_id`'s frame of the same stamp.
  void add(const std::string& source_id, const TrackedFrame& tracked);
  // The identities of source_id's frame stamped stamp_ns, taken out; empty when none were kept.
  ByAgent take(const std::string& source_id, std::int64_t stamp_ns);
  // Lets go of those kept for max_wait; returns how many frames.
  std::size_t expire();
  std::size_t frames() const { return frames_.size(); }

 private:
  using Key = std::tuple<std::string, std::int64_t>;
  core::ReceiverClock clock_;
  core::PendingFrames<Key, ByAgent> frames_;
};

}  // namespace roadcast::autoware

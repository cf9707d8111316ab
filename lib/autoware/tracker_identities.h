// What Autoware's tracker said of each object of its recent messages that RoadCast hands back
// unchanged, met with the frame made of the same message (same source, same stamp): its
// PredictedObjects carry the tracker's UUID, classification, shape and existence probability.
// The two arrive in either order, the message straight from the tracker and the frame after the
// input service and the trajectory workers; whichever comes first waits for the other. A frame
// never goes out without its message: planning follows an object by the tracker's UUID, and an
// object under another id would be a new object to it. A message whose frame never comes is let
// go; a frame whose message never comes (lost in discovery, say) is given up and counted.
// Bounded by count (a further wait lets go of the oldest) and by the receiver's clock (nothing
// waits longer than max_wait), never by the stamps the tracker sends.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <tuple>
#include <unordered_map>

#include "autoware/frame_join.h"
#include "autoware/tracked_frame.h"
#include "core/pending_frames.h"
#include "core/receiver_clock.h"

namespace roadcast::autoware {

class TrackerIdentities {
 public:
  using ByAgent = std::unordered_map<core::AgentId, TrackerIdentity>;
  // A frame with its tracker's identities.
  struct Met {
    JoinedFrame joined;
    ByAgent identities;
  };

  TrackerIdentities(std::size_t max_waiting, std::int64_t max_wait_ns, core::ReceiverClock clock = core::steady_now_ns);

  // The tracker's message, as `source_id`'s frame of the same stamp: that frame when it waited.
  std::optional<Met> add(const std::string& source_id, const TrackedFrame& tracked);
  // A complete frame: with its identities when its message is in, else it waits for the message.
  std::optional<Met> meet(JoinedFrame joined);
  // Lets go of what waited for max_wait; returns how many frames and messages.
  std::size_t expire();
  // Frames given up for want of their message: let go of by count or by the clock.
  std::uint64_t frames_given_up() const { return frames_given_up_; }
  std::size_t waiting() const { return waiting_.size(); }

 private:
  using Key = std::tuple<std::string, std::int64_t>;
  // One of the two, whichever came first.
  struct Waiting {
    std::optional<ByAgent> identities;
    std::optional<JoinedFrame> frame;
  };
  using Pending = core::PendingFrames<Key, Waiting>;

  Pending::iterator entry(const Key& key);
  void count_let_go(const Waiting& w) { frames_given_up_ += w.frame ? 1 : 0; }

  core::ReceiverClock clock_;
  Pending waiting_;
  std::uint64_t frames_given_up_ = 0;
};

}  // namespace roadcast::autoware

// What arrived on one output topic during a load case, frame by frame: a frame (sequence number
// of its source frame) is whole when every shard's part has arrived, and its latency is that of
// the last part (what a consumer joining the parts waits for). Thread-safe: the topic's reader
// thread records while the case runs.
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "loadtest_report.pb.h"

namespace roadcast::loadtest {

class FrameArrivals {
 public:
  explicit FrameArrivals(std::string topic) : topic_(std::move(topic)) {}

  // One sample of the frame `sequence`, stamped stamp_ns at the source, received at received_ns
  // (same clock), part of a frame split into `parts` samples (1 unless sharded).
  void record(std::uint64_t sequence, std::int64_t stamp_ns, std::int64_t received_ns, std::uint32_t parts, std::uint64_t payload_bytes);

  // Scores the frames first..last (inclusive, the scored window's source frames): each one that
  // did not arrive whole counts as missing; throughput is whole frames per second over
  // window_s. Latency is from each frame's source stamp, or, given `origin`, from when the frame
  // arrived there (the input topic as the load test received it: for replays whose stamps keep
  // the recorded pace, not the sending time; not this one). Parts beyond `parts` count in duplicates().
  report::TopicLoad score(std::uint64_t first, std::uint64_t last, double window_s, const FrameArrivals* origin = nullptr) const;
  std::uint64_t duplicates() const;
  // For the input topic, whose frames define the scored window: the first frame received at or
  // after received_ns, the last frame, and when a frame was received; nullopt when there is none.
  std::optional<std::uint64_t> first_received_from(std::int64_t received_ns) const;
  std::optional<std::uint64_t> last() const;
  std::optional<std::int64_t> received_of(std::uint64_t sequence) const;
  // Whether frame `sequence` arrived whole.
  bool whole(std::uint64_t sequence) const;
  // The frames first..last that arrived whole: sequence -> (source stamp, receipt of the last part), ns.
  std::map<std::uint64_t, std::pair<std::int64_t, std::int64_t>> whole_frames(std::uint64_t first, std::uint64_t last) const;
  const std::string& topic() const { return topic_; }

 private:
  struct Frame {
    std::int64_t stamp_ns = 0;
    std::int64_t last_received_ns = 0;
    std::uint32_t parts_expected = 1;
    std::uint32_t parts_received = 0;
    std::uint64_t payload_bytes = 0;
  };
  std::string topic_;
  mutable std::mutex mutex_;
  std::map<std::uint64_t, Frame> frames_;
  std::uint64_t duplicates_ = 0;
};

}  // namespace roadcast::loadtest

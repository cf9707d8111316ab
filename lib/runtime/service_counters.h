// What a service counts about its work, reported on rc/status: frames in and out, drops,
// refusals by reason, events by name (resets, evictions, failed writes), the state it holds, and
// processing-time percentiles over the most recent frames.
//
// dropped: frames that never reached the stage: the gaps in each source's sequence numbers,
// less the frames the stage saw and refused (those count once, under their reason).
#pragma once

#include <cstdint>
#include <mutex>
#include <vector>

#include "core/rejection.h"
#include "core/service_event.h"

namespace roadcast::runtime {

struct CounterSnapshot {
  std::uint64_t frames_in = 0;
  std::uint64_t frames_out = 0;
  std::uint64_t dropped = 0;
  core::RejectionCounts rejected;
  core::ServiceEventCounts events;
  std::uint64_t sources = 0;         // sources in state now
  std::uint64_t tracked_agents = 0;  // agents in state now, over all sources
  double processing_p50_us = 0.0;
  double processing_p99_us = 0.0;
};

// Thread-safe: the DDS callbacks and the status timer touch it from different threads.
class ServiceCounters {
 public:
  explicit ServiceCounters(std::size_t latency_window = 1024);

  void frame_in();
  void frame_out(double processing_us);
  void dropped(std::uint64_t n = 1);
  void rejected(core::RejectReason reason, std::int64_t n = 1);
  void event(core::ServiceEvent event, std::int64_t n = 1);
  void set_state_size(std::uint64_t sources, std::uint64_t tracked_agents);
  CounterSnapshot snapshot() const;

 private:
  mutable std::mutex mutex_;
  CounterSnapshot totals_;
  std::vector<double> latencies_us_;  // ring buffer of the last window's processing times
  std::size_t next_ = 0;
  bool full_ = false;
};

}  // namespace roadcast::runtime

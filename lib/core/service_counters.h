// What a service counts about its work, reported on rc/status: frames in and out, drops,
// refusals by reason, and processing-time percentiles over the most recent frames.
#pragma once

#include <cstdint>
#include <mutex>
#include <vector>

#include "core/rejection.h"

namespace roadcast::core {

struct CounterSnapshot {
  std::uint64_t frames_in = 0;
  std::uint64_t frames_out = 0;
  std::uint64_t dropped = 0;
  RejectionCounts rejected;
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
  void rejected(RejectReason reason, std::int64_t n = 1);
  CounterSnapshot snapshot() const;

 private:
  mutable std::mutex mutex_;
  CounterSnapshot totals_;
  std::vector<double> latencies_us_;  // ring buffer of the last window's processing times
  std::size_t next_ = 0;
  bool full_ = false;
};

}  // namespace roadcast::core

#include "runtime/service_counters.h"

#include "util/percentile.h"

#include <algorithm>
#include <cmath>

namespace roadcast::runtime {

ServiceCounters::ServiceCounters(std::size_t latency_window) : latencies_us_(std::max<std::size_t>(latency_window, 1)) {}

void ServiceCounters::frame_in() {
  std::lock_guard lock(mutex_);
  ++totals_.frames_in;
}

void ServiceCounters::frame_out(double processing_us) {
  std::lock_guard lock(mutex_);
  ++totals_.frames_out;
  latencies_us_[next_] = processing_us;
  next_ = (next_ + 1) % latencies_us_.size();
  full_ = full_ || next_ == 0;
}

void ServiceCounters::dropped(std::uint64_t n) {
  std::lock_guard lock(mutex_);
  totals_.dropped += n;
}

void ServiceCounters::rejected(core::RejectReason reason, std::int64_t n) {
  std::lock_guard lock(mutex_);
  totals_.rejected.add(reason, n);
}

void ServiceCounters::event(core::ServiceEvent event, std::int64_t n) {
  std::lock_guard lock(mutex_);
  totals_.events.add(event, n);
}

void ServiceCounters::set_state_size(std::uint64_t sources, std::uint64_t tracked_agents) {
  std::lock_guard lock(mutex_);
  totals_.sources = sources;
  totals_.tracked_agents = tracked_agents;
}

CounterSnapshot ServiceCounters::snapshot() const {
  std::vector<double> recent;
  CounterSnapshot out;
  {
    std::lock_guard lock(mutex_);
    out = totals_;
    recent.assign(latencies_us_.begin(), latencies_us_.begin() + static_cast<std::ptrdiff_t>(full_ ? latencies_us_.size() : next_));
  }
  if (!recent.empty()) {
    out.processing_p50_us = util::nearest_rank(recent, 0.5);
    out.processing_p99_us = util::nearest_rank(recent, 0.99);
  }
  return out;
}

}  // namespace roadcast::runtime

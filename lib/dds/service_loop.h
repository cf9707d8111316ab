// The loop every RoadCast service runs: take samples of its input topic as they come, hand each
// to the stage, publish rc/status once a period, until SIGINT or SIGTERM; and the rate-limited
// logging of refused input and of the stages' events.
#pragma once

#include <chrono>
#include <functional>
#include <string>

#include <spdlog/spdlog.h>

#include "core/frame_validator.h"
#include "core/service_counters.h"
#include "core/service_event.h"
#include "core/stop_signal.h"
#include "dds/participant.h"
#include "dds/status_publisher.h"

namespace roadcast::dds {

// Logs the first ten, then every thousandth: a flood of bad input cannot flood the log.
class LogThrottle {
 public:
  bool next() { return logged_++ < 10 || logged_ % 1000 == 1; }

 private:
  std::uint64_t logged_ = 0;
};

// on_sample returns whether it published an output; its time counts as processing time then. An
// exception out of it is counted (internal_error) and logged, and the loop goes on. After every
// sample, and at least every 100 ms without one, `housekeeping` runs (idle sources evicted, state
// sizes taken) and rc/status is published if its period has passed: one sample at a time, so the
// status keeps its period under any input rate.
template <typename T, typename PubSubType>
void serve(Reader<T, PubSubType>& input, StatusPublisher& status, core::ServiceCounters& counters,
           const std::function<bool(T&)>& on_sample, const std::function<void()>& housekeeping) {
  status.publish(::roadcast::STARTING);
  LogThrottle throttle;
  T sample;
  auto between_samples = [&] {
    housekeeping();
    status.tick();
  };
  while (!core::stop_requested()) {
    input.wait(std::chrono::milliseconds(100));
    while (!core::stop_requested() && input.take(sample)) {
      counters.frame_in();
      const auto start = std::chrono::steady_clock::now();
      try {
        if (on_sample(sample)) {
          counters.frame_out(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
        }
      } catch (const std::exception& e) {
        counters.rejected(core::RejectReason::kInternalError);
        if (throttle.next()) spdlog::error("a sample could not be processed ({}): {}", "internal_error", e.what());
      }
      between_samples();
    }
    between_samples();
  }
  status.publish(::roadcast::STOPPING);
}

// Counts every refusal and logs the first ten, then every thousandth.
class RefusalLog {
 public:
  explicit RefusalLog(core::ServiceCounters& counters) : counters_(counters) {}
  void record(const std::string& source_id, std::uint64_t sequence, core::RejectReason reason, const std::string& what);
  void record(const std::string& source_id, std::uint64_t sequence, const core::ValidationResult& validation);

 private:
  core::ServiceCounters& counters_;
  LogThrottle throttle_;
};

// The stages' event sink: counts every event and logs the first ten, then every thousandth.
class EventLog {
 public:
  explicit EventLog(core::ServiceCounters& counters) : counters_(counters) {}
  core::ServiceEventSink sink();

 private:
  core::ServiceCounters& counters_;
  LogThrottle throttle_;
};

}  // namespace roadcast::dds

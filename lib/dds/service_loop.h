// The loop every RoadCast service runs: take samples of its input topic as they come, hand each
// to the stage, publish rc/status once a period, until SIGINT or SIGTERM; and the rate-limited
// logging of refused input.
#pragma once

#include <chrono>
#include <functional>
#include <string>

#include <spdlog/spdlog.h>

#include "core/frame_validator.h"
#include "core/service_counters.h"
#include "core/stop_signal.h"
#include "dds/participant.h"
#include "dds/status_publisher.h"

namespace roadcast::dds {

// on_sample returns whether it published an output; its time counts as processing time then.
template <typename T, typename PubSubType>
void serve(Reader<T, PubSubType>& input, StatusPublisher& status, core::ServiceCounters& counters,
           const std::function<bool(T&)>& on_sample) {
  status.publish(::roadcast::STARTING);
  T sample;
  while (!core::stop_requested()) {
    input.wait(std::chrono::milliseconds(100));
    while (!core::stop_requested() && input.take(sample)) {
      counters.frame_in();
      const auto start = std::chrono::steady_clock::now();
      if (on_sample(sample)) {
        counters.frame_out(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
      }
    }
    status.tick();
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
  std::uint64_t logged_ = 0;
};

}  // namespace roadcast::dds

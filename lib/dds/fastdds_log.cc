#include "dds/fastdds_log.h"

#include <atomic>
#include <memory>
#include <mutex>

#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutConsumer.hpp>
#include <spdlog/spdlog.h>

#include "runtime/log_limiter.h"
#include "util/printable.h"

namespace roadcast::dds {

namespace {

using eprosima::fastdds::dds::Log;

std::atomic<std::uint64_t> oversized_count = 0;

class RoutingConsumer : public eprosima::fastdds::dds::LogConsumer {
 public:
  void Consume(const Log::Entry& entry) override {
    if (entry.kind == Log::Kind::Error && entry.context.category != nullptr &&
        is_oversized_sample_refusal(entry.context.category, entry.message)) {
      oversized_count.fetch_add(1, std::memory_order_relaxed);
      if (auto left_out = limiter_.admit("oversized_sample")) {
        spdlog::warn("a sample over its reader's size limit was dropped by Fast DDS before being assembled (oversized_sample): {}{}",
                     util::printable(entry.message, 200), runtime::LogLimiter::left_out(*left_out));
      }
      return;
    }
    fastdds_.Consume(entry);
  }

 private:
  eprosima::fastdds::dds::StdoutConsumer fastdds_;
  runtime::LogLimiter limiter_;
};

}  // namespace

bool is_oversized_sample_refusal(std::string_view category, std::string_view message) {
  // ReaderHistory::can_change_be_added_nts (Fast DDS 2.9), the one place a PREALLOCATED reader refuses a sample by size.
  return category == "RTPS_READER_HISTORY" && message.find("is larger than the history payload size") != std::string_view::npos;
}

void route_fastdds_log() {
  static std::once_flag once;
  std::call_once(once, [] {
    Log::ClearConsumers();
    Log::RegisterConsumer(std::make_unique<RoutingConsumer>());
  });
}

std::uint64_t oversized_samples() { return oversized_count.load(std::memory_order_relaxed); }

}  // namespace roadcast::dds

#include "runtime/stage_logs.h"

#include <spdlog/spdlog.h>

#include "util/printable.h"

namespace roadcast::runtime {

void RefusalLog::record(const std::string& source_id, std::uint64_t sequence, core::RejectReason reason, const std::string& what) {
  counters_.rejected(reason);
  if (auto left_out = log_.admit(core::reject_reason_name(reason))) {
    spdlog::warn("source '{}' sample {}: refused {} ({}){}", util::printable(source_id), sequence, util::printable(what, 256),
                 core::reject_reason_name(reason), LogLimiter::left_out(*left_out));
  }
}

void RefusalLog::record(const std::string& source_id, std::uint64_t sequence, const core::ValidationResult& v) {
  for (const core::Rejection& r : v.rejections) {
    record(source_id, sequence, r.reason, (r.agent ? "agent " + std::to_string(*r.agent) : "the frame") + ": " + r.detail);
  }
}

core::ServiceEventSink EventLog::sink() {
  return [this](core::ServiceEvent event, const std::string& source_id, std::uint64_t count) {
    counters_.event(event, static_cast<std::int64_t>(count));
    if (auto left_out = log_.admit(core::service_event_name(event))) {
      spdlog::info("source '{}': {}{}{}", util::printable(source_id), core::service_event_name(event),
                   count > 1 ? " x" + std::to_string(count) : std::string(), LogLimiter::left_out(*left_out));
    }
  };
}

}  // namespace roadcast::runtime

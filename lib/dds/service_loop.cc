#include "dds/service_loop.h"

namespace roadcast::dds {

void RefusalLog::record(const std::string& source_id, std::uint64_t sequence, core::RejectReason reason, const std::string& what) {
  counters_.rejected(reason);
  if (throttle_.next()) {
    // A hostile source id could be megabytes long: log its head only.
    spdlog::warn("source '{}' sample {}: refused {} ({})", source_id.substr(0, 64), sequence, what, core::reject_reason_name(reason));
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
    if (throttle_.next()) {
      spdlog::info("source '{}': {}{}", source_id.substr(0, 64), core::service_event_name(event),
                   count > 1 ? " x" + std::to_string(count) : std::string());
    }
  };
}

}  // namespace roadcast::dds

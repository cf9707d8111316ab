#include "dds/service_loop.h"

namespace roadcast::dds {

void RefusalLog::record(const std::string& source_id, std::uint64_t sequence, core::RejectReason reason,
                        const std::string& what) {
  counters_.rejected(reason);
  if (logged_ < 10 || logged_ % 1000 == 0) {
    // A hostile source id could be megabytes long: log its head only.
    spdlog::warn("source '{}' sample {}: refused {} ({})", source_id.substr(0, 64), sequence, what,
                 core::reject_reason_name(reason));
  }
  ++logged_;
}

void RefusalLog::record(const std::string& source_id, std::uint64_t sequence, const core::ValidationResult& v) {
  for (const core::Rejection& r : v.rejections) {
    record(source_id, sequence, r.reason, (r.agent ? "agent " + std::to_string(*r.agent) : "the frame") + ": " + r.detail);
  }
}

}  // namespace roadcast::dds

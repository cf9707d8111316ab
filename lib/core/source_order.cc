#include "core/source_order.h"

namespace roadcast::core {

SourceOrder::Admitted SourceOrder::admit(const std::string& source_id, std::int64_t stamp_ns, std::uint64_t sequence) {
  Admitted a;
  const auto it = last_.find(source_id);
  if (it == last_.end()) {
    if (last_.size() >= max_sources_) {
      a.refused = RejectReason::kTooManySources;
      return a;
    }
    last_.emplace(source_id, Last{stamp_ns, sequence});
    return a;
  }
  if (stamp_ns <= it->second.stamp_ns) {
    a.refused = RejectReason::kStampNotIncreasing;
    return a;
  }
  if (sequence > it->second.sequence + 1) a.missed_frames = sequence - it->second.sequence - 1;
  it->second = {stamp_ns, sequence};
  return a;
}

}  // namespace roadcast::core

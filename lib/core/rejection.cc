#include "core/rejection.h"

namespace roadcast::core {

std::string_view reject_reason_name(RejectReason r) {
  static constexpr std::array<std::string_view, kRejectReasonCount> kNames = {
      "non_finite_value", "absurd_coordinate",    "absurd_size",
      "absurd_velocity",  "duplicate_id",         "unknown_class",
      "stamp_not_increasing", "empty_frame",      "too_many_agents",
      "oversized_source_id",  "too_many_sources", "malformed_sample"};
  const auto i = static_cast<std::size_t>(r);
  return i < kNames.size() ? kNames[i] : std::string_view("invalid");
}

std::int64_t RejectionCounts::total() const {
  std::int64_t sum = 0;
  for (const auto c : counts_) sum += c;
  return sum;
}

RejectionCounts& RejectionCounts::operator+=(const RejectionCounts& other) {
  for (std::size_t i = 0; i < counts_.size(); ++i) counts_[i] += other.counts_[i];
  return *this;
}

}  // namespace roadcast::core

#include "core/rejection.h"

#include <array>

namespace roadcast::core {

std::string_view reject_reason_name(RejectReason r) {
  static constexpr std::array<std::string_view, kRejectReasonCount> kNames = {
      "non_finite_value", "absurd_coordinate",    "absurd_size",    "absurd_velocity", "duplicate_id",
      "unknown_class",    "stamp_not_increasing", "empty_frame",    "too_many_agents", "oversized_source_id",
      "malformed_sample", "too_many_edges",       "internal_error", "oversized_sample"};
  const auto i = static_cast<std::size_t>(r);
  return i < kNames.size() ? kNames[i] : std::string_view("invalid");
}

}  // namespace roadcast::core

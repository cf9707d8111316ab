// Why an input sample or agent was refused, and how many were, by reason.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace roadcast::core {

enum class RejectReason : std::uint8_t {
  // Agent-level: the agent is dropped, the rest of its frame is kept.
  kNonFiniteValue = 0,
  kAbsurdCoordinate,
  kAbsurdSize,
  kAbsurdVelocity,
  kDuplicateId,  // every agent carrying an id seen twice in one frame: none of them can be trusted
  kUnknownClass,
  // Frame-level: the whole frame is dropped.
  kStampNotIncreasing,
  kEmptyFrame,
  kTooManyAgents,
  kOversizedSourceId,  // a source name longer than the limit
  kTooManySources,     // a new source beyond the number a service keeps state for
  kMalformedSample,    // a sample that does not convert (e.g. an array of the wrong length)
};
inline constexpr int kRejectReasonCount = 12;

std::string_view reject_reason_name(RejectReason r);

class RejectionCounts {
 public:
  void add(RejectReason r, std::int64_t n = 1) { counts_[static_cast<std::size_t>(r)] += n; }
  std::int64_t count(RejectReason r) const { return counts_[static_cast<std::size_t>(r)]; }
  std::int64_t total() const;
  RejectionCounts& operator+=(const RejectionCounts& other);

 private:
  std::array<std::int64_t, kRejectReasonCount> counts_{};
};

}  // namespace roadcast::core

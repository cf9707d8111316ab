// Why an input sample or agent was refused, and how many were, by reason.
#pragma once

#include <cstdint>
#include <string_view>

#include "core/enum_counts.h"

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
  kStampNotIncreasing,  // a repeat or a reordering (a larger jump resets the source instead)
  kEmptyFrame,
  kTooManyAgents,
  kOversizedSourceId,  // a source name longer than the limit
  kMalformedSample,    // a sample that does not convert (e.g. an array of the wrong length)
  kTooManyEdges,       // the frame's graph would pass the cost limit (GraphConfig.max_edges)
  kInternalError,      // processing threw: the sample is dropped and its source reset
  kOversizedSample,    // over its reader's byte limit: Fast DDS dropped it before assembling it
};
inline constexpr int kRejectReasonCount = 14;

std::string_view reject_reason_name(RejectReason r);

using RejectionCounts = EnumCounts<RejectReason, kRejectReasonCount>;

}  // namespace roadcast::core

// What happens to a service's state besides refusals, counted on rc/status by name: sources reset
// or evicted (core::SourceTable), agents forgotten at the per-source cap, writes that failed.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "core/enum_counts.h"

namespace roadcast::core {

enum class ServiceEvent : std::uint8_t {
  kSourceResetSequence = 0,   // its sequence number went back: a restarted source
  kSourceResetStampJump,      // its stamp moved by more than SourceLimits.max_stamp_jump_s
  kSourceResetInternalError,  // processing one of its samples threw
  kSourceEvictedIdle,         // nothing accepted for SourceLimits.idle_timeout_s (receiver's clock)
  kSourceEvictedLru,          // the least recently used source, to make room for a new one
  kAgentEvicted,              // an agent forgotten at SourceLimits.max_tracked_agents
  kWriteFailed,               // a DDS write returned an error
  kFrameGivenUp,              // roadcast-autoware: a frame whose agents or forecasts never all came
  kForecastCut,               // roadcast-autoware: modes or steps beyond Autoware's bounds left out
  kCertificateExpiring,       // 1 while the identity's certificate expires within 30 days (checked at start)
  kSourceEvictedBudget,       // a least recently heard source let go: the service held more than SourceLimits.max_tracked_agents_total
  kPathConstantVelocity,      // roadcast-autoware: an object without a forecast given a constant-velocity path
};
inline constexpr int kServiceEventCount = 12;

std::string_view service_event_name(ServiceEvent e);

using ServiceEventCounts = EnumCounts<ServiceEvent, kServiceEventCount>;

// Where a stage reports its events: the service counts them and logs them (rate-limited).
using ServiceEventSink = std::function<void(ServiceEvent event, const std::string& source_id, std::uint64_t count)>;

}  // namespace roadcast::core

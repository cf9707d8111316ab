#include "core/service_event.h"

#include <array>

namespace roadcast::core {

std::string_view service_event_name(ServiceEvent e) {
  static constexpr std::array<std::string_view, kServiceEventCount> kNames = {
      "source_reset_sequence", "source_reset_stamp_jump", "source_reset_internal_error",
      "source_evicted_idle",   "source_evicted_lru",      "agent_evicted",
      "write_failed",          "frame_given_up",          "forecast_cut",
      "certificate_expiring",  "source_evicted_budget",   "path_constant_velocity"};
  const auto i = static_cast<std::size_t>(e);
  return i < kNames.size() ? kNames[i] : std::string_view("invalid");
}

}  // namespace roadcast::core

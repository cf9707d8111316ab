// The behavior classes of the paper.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace roadcast::behavior {

enum class BehaviorLabel : std::uint8_t {
  kOverspeeding = 0,  // aggressive
  kNeutral = 1,
  kUnderspeeding = 2,  // conservative
  kUnknown = 3,        // theta' not yet defined (agent seen for less than a window)
};
inline constexpr int kBehaviorClassCount = 3;  // the three real classes, without kUnknown

std::string_view behavior_label_name(BehaviorLabel label);

// One agent's label, as either classifier gives it.
struct AgentLabel {
  std::uint64_t agent_id = 0;
  BehaviorLabel label = BehaviorLabel::kUnknown;
  double theta_rate = 0.0;  // the rule's averaged forecast theta' (NaN when UNKNOWN); 0 from the learned classifier
};

}  // namespace roadcast::behavior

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

}  // namespace roadcast::behavior

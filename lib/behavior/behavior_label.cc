#include "behavior/behavior_label.h"

#include <array>

namespace roadcast::behavior {

std::string_view behavior_label_name(BehaviorLabel label) {
  static constexpr std::array<std::string_view, 4> kNames = {"OVERSPEEDING", "NEUTRAL", "UNDERSPEEDING", "UNKNOWN"};
  const auto i = static_cast<std::size_t>(label);
  return i < kNames.size() ? kNames[i] : std::string_view("INVALID");
}

}  // namespace roadcast::behavior

#include "core/agent.h"

#include <array>

namespace roadcast::core {
namespace {
constexpr std::array<std::string_view, kAgentClassCount> kNames = {"car", "truck", "cyclist", "pedestrian", "other"};
}

std::string_view agent_class_name(AgentClass c) {
  const auto i = static_cast<std::size_t>(c);
  return i < kNames.size() ? kNames[i] : std::string_view("invalid");
}

std::optional<AgentClass> agent_class_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) return static_cast<AgentClass>(i);
  }
  return std::nullopt;
}

}  // namespace roadcast::core

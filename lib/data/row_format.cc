#include "data/row_format.h"

#include <filesystem>

namespace roadcast::data {

RowFormat::Origin RowFormat::origin_of(const std::string& path) const { return {std::filesystem::path(path).filename().string(), {}}; }

core::AgentClass class_from_vocabulary(std::string_view value, std::initializer_list<ClassName> vocabulary) {
  for (const ClassName& c : vocabulary) {
    if (c.value == value) return c.cls;
  }
  throw FieldError("unknown agent class '" + std::string(value) + "'", core::RejectReason::kUnknownClass);
}

void read_agent_columns(const LineFields& f, const ColumnIndex& columns, const AgentColumns& names, core::Agent& agent) {
  agent.x_m = f.number(columns[names.x]);
  agent.y_m = f.number(columns[names.y]);
  const auto optional_number = [&](std::string_view name) { return name.empty() ? 0.0 : f.number_or(columns[name], 0.0); };
  agent.heading_rad = optional_number(names.heading);
  agent.has_heading = !names.heading.empty() && !f.text(columns[names.heading]).empty();
  agent.length_m = optional_number(names.length);
  agent.width_m = optional_number(names.width);
  if (!names.vx.empty() && !names.vy.empty()) {
    agent.has_velocity = true;
    agent.vx_mps = f.number(columns[names.vx]);
    agent.vy_mps = f.number(columns[names.vy]);
  }
}

}  // namespace roadcast::data

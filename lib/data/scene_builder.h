// Collects per-agent rows of one recording (any order) into a Scene on a fixed time grid, with
// interned agent ids, and validates every frame (core::FrameValidator): refused agents are counted
// in the report with the line they came from.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/read_report.h"
#include "core/scene.h"

namespace roadcast::data {

class SceneBuilder {
 public:
  // nominal_step_ns: the source's sampling step; 0 = the median step between distinct stamps.
  SceneBuilder(std::string name, std::int64_t nominal_step_ns);

  // `agent.id` is ignored: the source's id string is interned into an AgentId.
  void add(std::int64_t stamp_ns, const std::string& source_id, core::Agent agent, std::int64_t line);
  core::Scene build(core::ReadReport& report);

 private:
  struct Row {
    std::int64_t stamp_ns;
    core::Agent agent;
    std::int64_t line;
  };
  std::string name_;
  std::int64_t nominal_step_ns_;
  std::vector<Row> rows_;
  std::unordered_map<std::string, core::AgentId> ids_;
  std::vector<std::string> names_;  // by id - 1
};

}  // namespace roadcast::data

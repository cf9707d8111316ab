// All agents of one source seen at one instant.
#pragma once

#include <cstdint>
#include <vector>

#include "core/agent.h"

namespace roadcast::core {

struct Frame {
  std::int64_t stamp_ns = 0;
  std::uint64_t sequence = 0;
  // Index on the scene's fixed time grid: (stamp - scene start) / step, rounded. Gaps in the
  // recording are gaps in this index, never filled.
  std::int64_t index = 0;
  std::vector<Agent> agents;
};

}  // namespace roadcast::core

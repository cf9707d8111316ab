// Which of N trajectory workers forecasts an agent: shard = mix(id) mod N, with mix the
// SplitMix64 finalizer, so ids that share a pattern (all even, say) still spread evenly. Every
// worker of a scene sees every frame and keeps only its own agents; any program can apply the
// same rule to know which worker an agent's forecast comes from.
#pragma once

#include <cstdint>

#include "core/agent.h"

namespace roadcast::core {

class AgentShard {
 public:
  // Throws std::invalid_argument unless count >= 1 and index < count.
  AgentShard(std::uint32_t index, std::uint32_t count);
  static std::uint32_t of(AgentId id, std::uint32_t count);
  bool owns(AgentId id) const { return count_ == 1 || of(id, count_) == index_; }
  std::uint32_t index() const { return index_; }
  std::uint32_t count() const { return count_; }

 private:
  std::uint32_t index_, count_;
};

}  // namespace roadcast::core

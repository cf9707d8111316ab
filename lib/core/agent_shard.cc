#include "core/agent_shard.h"

#include <stdexcept>
#include <string>

namespace roadcast::core {

AgentShard::AgentShard(std::uint32_t index, std::uint32_t count) : index_(index), count_(count) {
  if (count < 1 || index >= count) {
    throw std::invalid_argument("shard " + std::to_string(index) + " of " + std::to_string(count) +
                                ": need shard_count >= 1 and shard_index < shard_count");
  }
}

std::uint32_t AgentShard::of(AgentId id, std::uint32_t count) {
  std::uint64_t z = static_cast<std::uint64_t>(id) + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<std::uint32_t>(z % count);
}

}  // namespace roadcast::core

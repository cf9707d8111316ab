#include "autoware/object_uuid.h"

namespace roadcast::autoware {

std::array<std::uint8_t, 16> object_uuid(std::string_view source_id, core::AgentId agent_id) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;  // FNV-1a offset basis and prime
  for (const char c : source_id) {
    hash ^= static_cast<std::uint8_t>(c);
    hash *= 0x100000001b3ULL;
  }
  std::array<std::uint8_t, 16> uuid{};
  for (int i = 0; i < 8; ++i) {
    uuid[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(hash >> (56 - 8 * i));
    uuid[static_cast<std::size_t>(8 + i)] = static_cast<std::uint8_t>(agent_id >> (56 - 8 * i));
  }
  return uuid;
}

}  // namespace roadcast::autoware

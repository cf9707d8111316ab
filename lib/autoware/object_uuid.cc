#include "autoware/object_uuid.h"

namespace roadcast::autoware {

namespace {

template <typename Bytes>
std::uint64_t fnv1a(const Bytes& bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;  // FNV-1a offset basis and prime
  for (const auto b : bytes) {
    hash ^= static_cast<std::uint8_t>(b);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

}  // namespace

std::array<std::uint8_t, 16> object_uuid(std::string_view source_id, core::AgentId agent_id) {
  const std::uint64_t hash = fnv1a(source_id);
  std::array<std::uint8_t, 16> uuid{};
  for (int i = 0; i < 8; ++i) {
    uuid[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(hash >> (56 - 8 * i));
    uuid[static_cast<std::size_t>(8 + i)] = static_cast<std::uint8_t>(agent_id >> (56 - 8 * i));
  }
  return uuid;
}

core::AgentId agent_id_of(const std::array<std::uint8_t, 16>& uuid) { return fnv1a(uuid); }

}  // namespace roadcast::autoware

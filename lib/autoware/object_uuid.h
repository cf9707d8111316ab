// The UUID Autoware identifies an object by, made from what identifies a RoadCast agent: its
// source and its id. Stable (the same agent keeps it from frame to frame and across restarts of
// the adapter) and distinct for agents of different sources with the same id.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "core/agent.h"

namespace roadcast::autoware {

// Bytes 0-7: the 64-bit FNV-1a hash of source_id; bytes 8-15: the agent id, big-endian, so the id
// reads back from the UUID. Not an RFC 9562 UUID (no version or variant bits): Autoware reads the
// 16 bytes as an identity only.
std::array<std::uint8_t, 16> object_uuid(std::string_view source_id, core::AgentId agent_id);

}  // namespace roadcast::autoware

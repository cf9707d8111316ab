// The UUID Autoware identifies an object by, made from what identifies a RoadCast agent: its
// source and its id. Stable (the same agent keeps it from frame to frame and across restarts of
// the adapter) and distinct for agents of different sources with the same id. And the other way:
// the agent id of an object Autoware's tracker names.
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

// The agent id of an object Autoware's tracker names by `uuid`: the 64-bit FNV-1a hash of its 16
// bytes (a hash, not a fold of its halves: UUIDs made from counters differ in patterns a fold
// cancels). Stateless, so every process that reads the tracker gives an object the same id, for as
// long as the tracker keeps its UUID, and across restarts. Two UUIDs hash to one id about once in
// 2^64 pairs; if two in one frame did, the validator refuses both as duplicate_id rather than
// merge their tracks.
core::AgentId agent_id_of(const std::array<std::uint8_t, 16>& uuid);

}  // namespace roadcast::autoware

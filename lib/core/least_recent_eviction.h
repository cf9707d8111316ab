// The per-source agent cap: what a source's state forgets when it tracks too many agents.
#pragma once

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace roadcast::core {

// Erases the entries of `map` (agent id -> state) least recently seen until at most `max_entries`
// are left, never one seen at `frame_stamp_ns` (the frame in hand: so at least its agents stay).
// last_seen(state) is an entry's last stamp. Returns how many were erased; O(n) when over the cap.
template <typename Map, typename LastSeen>
std::size_t evict_least_recent(Map& map, std::size_t max_entries, std::int64_t frame_stamp_ns, LastSeen&& last_seen) {
  if (map.size() <= max_entries) return 0;
  std::vector<std::pair<std::int64_t, typename Map::key_type>> older;
  older.reserve(map.size());
  for (const auto& [id, state] : map) {
    if (const std::int64_t t = last_seen(state); t != frame_stamp_ns) older.emplace_back(t, id);
  }
  const std::size_t excess = std::min(map.size() - max_entries, older.size());
  std::nth_element(older.begin(), older.begin() + static_cast<std::ptrdiff_t>(excess), older.end());
  for (std::size_t k = 0; k < excess; ++k) map.erase(older[k].second);
  return excess;
}

}  // namespace roadcast::core

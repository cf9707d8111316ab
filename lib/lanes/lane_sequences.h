// The lanelet sequences an agent on a lanelet can drive within a reach: depth first along the
// successors until the lanes behind the agent's position add up to the reach, each fork splitting
// the sequence's share equally (so the shares of all sequences from one lanelet sum to 1).
#pragma once

#include <cstddef>
#include <vector>

#include "map/lanelet_map.h"

namespace roadcast::lanes {

struct LaneSequence {
  std::vector<std::size_t> lanelets;  // indices in the map, the start first
  double share = 1.0;
};

// From `start`, with `remaining_on_start_m` of it still ahead of the agent; at most max_sequences
// (the first found, depth first) and max_lanelets lanelets each (a loop of zero-length lanelets
// cannot run away).
std::vector<LaneSequence> lane_sequences(const map::LaneletMap& map, std::size_t start, double remaining_on_start_m, double reach_m,
                                         std::size_t max_sequences, std::size_t max_lanelets = 64);

}  // namespace roadcast::lanes

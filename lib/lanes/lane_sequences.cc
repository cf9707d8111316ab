#include "lanes/lane_sequences.h"

#include <algorithm>

namespace roadcast::lanes {

namespace {

struct Search {
  const map::LaneletMap& map;
  double reach_m;
  std::size_t max_sequences, max_lanelets;
  std::vector<LaneSequence> found;

  void extend(std::vector<std::size_t>& sequence, double covered_m, double share) {
    if (found.size() >= max_sequences) return;
    const std::vector<std::size_t>& next = map.lanelets[sequence.back()].successors;
    if (covered_m >= reach_m || next.empty() || sequence.size() >= max_lanelets) {
      found.push_back({sequence, share});
      return;
    }
    for (const std::size_t n : next) {
      sequence.push_back(n);
      extend(sequence, covered_m + map.lanelets[n].length_m, share / static_cast<double>(next.size()));
      sequence.pop_back();
    }
  }
};

}  // namespace

std::vector<LaneSequence> lane_sequences(const map::LaneletMap& map, std::size_t start, double remaining_on_start_m, double reach_m,
                                         std::size_t max_sequences, std::size_t max_lanelets) {
  Search search{map, reach_m, max_sequences, max_lanelets, {}};
  search.found.reserve(std::min<std::size_t>(max_sequences, 4));
  std::vector<std::size_t> sequence;
  sequence.reserve(8);
  sequence.push_back(start);
  search.extend(sequence, remaining_on_start_m, 1.0);
  return search.found;
}

}  // namespace roadcast::lanes

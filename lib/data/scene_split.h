// Train/test splits by whole recording, never by window, so no recording leaks across the split.
// A recording's side depends only on its key (core::Scene::recording: the file name, or
// INTERACTION's location and number) and the seed: the same wherever the dataset is mounted, and
// stable when files are added or reordered.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace roadcast::data {

bool is_test_recording(const std::string& recording, double test_fraction, std::uint64_t seed);

// The test side taken place by place (core::Scene::place: INTERACTION's location), so that every
// place is scored: of each place's distinct recordings, the round(test_fraction x n) whose keys
// hash lowest (seeded), at least one of a place with two or more and never all of them. The sides
// still depend only on the keys and the seed, but a recording added to a place may move another
// across. place_recordings: (place, recording) pairs, repeats allowed. Returns the test side's
// recordings.
std::set<std::string> test_recordings_by_place(const std::vector<std::pair<std::string, std::string>>& place_recordings,
                                               double test_fraction, std::uint64_t seed);

}  // namespace roadcast::data

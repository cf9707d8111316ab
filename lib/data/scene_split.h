// Train/test splits by whole recording, never by window, so no recording leaks across the split.
// A recording's side depends only on its key (core::Scene::recording: the file name, or
// INTERACTION's location and number) and the seed: the same wherever the dataset is mounted, and
// stable when files are added or reordered.
#pragma once

#include <cstdint>
#include <string>

namespace roadcast::data {

bool is_test_recording(const std::string& recording, double test_fraction, std::uint64_t seed);

}  // namespace roadcast::data

// Train/test splits by whole scene (file), never by window, so no scene leaks across the split.
// A scene's side depends only on its name and the seed: stable when files are added or reordered.
#pragma once

#include <cstdint>
#include <string>

namespace roadcast::data {

bool is_test_scene(const std::string& name, double test_fraction, std::uint64_t seed);

}  // namespace roadcast::data

#include "data/scene_split.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace roadcast::data {
namespace {

// FNV-1a then a splitmix64 finalizer: a fixed hash, the same on every machine and build.
std::uint64_t stable_hash(const std::string& s, std::uint64_t seed) {
  std::uint64_t h = 1469598103934665603ULL ^ seed;
  for (const unsigned char c : s) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  h += 0x9e3779b97f4a7c15ULL;
  h = (h ^ (h >> 30)) * 0xbf58476d1ce4e5b9ULL;
  h = (h ^ (h >> 27)) * 0x94d049bb133111ebULL;
  return h ^ (h >> 31);
}

}  // namespace

bool is_test_recording(const std::string& recording, double test_fraction, std::uint64_t seed) {
  return static_cast<double>(stable_hash(recording, seed) >> 11) * 0x1.0p-53 < test_fraction;
}

std::set<std::string> test_recordings_by_place(const std::vector<std::pair<std::string, std::string>>& place_recordings,
                                               double test_fraction, std::uint64_t seed) {
  std::map<std::string, std::set<std::string>> by_place;
  for (const auto& [place, recording] : place_recordings) by_place[place].insert(recording);
  std::set<std::string> test;
  for (const auto& [place, recordings] : by_place) {
    // Ordered by hash, ties (never seen, but possible) by key: the same order on every machine.
    std::vector<std::pair<std::uint64_t, std::string>> ranked;
    for (const std::string& r : recordings) ranked.emplace_back(stable_hash(r, seed), r);
    std::sort(ranked.begin(), ranked.end());
    const auto n = ranked.size();
    std::size_t k = static_cast<std::size_t>(std::lround(test_fraction * static_cast<double>(n)));
    if (n >= 2) k = std::clamp<std::size_t>(k, 1, n - 1);
    for (std::size_t i = 0; i < k; ++i) test.insert(ranked[i].second);
  }
  return test;
}

}  // namespace roadcast::data

#include "data/scene_split.h"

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

}  // namespace roadcast::data

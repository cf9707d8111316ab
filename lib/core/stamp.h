// Arithmetic on int64 ns stamps that cannot overflow: a source may send any int64 stamp (both
// extremes included), and a difference or sum of two of them is clamped to +-INT64_MAX (never
// INT64_MIN, so its absolute value is defined too).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

namespace roadcast::core {

inline constexpr std::int64_t kStampMax = std::numeric_limits<std::int64_t>::max();

constexpr std::int64_t clamp_stamp(__int128 v) {
  return v > kStampMax ? kStampMax : v < -kStampMax ? -kStampMax : static_cast<std::int64_t>(v);
}
// later - earlier, clamped.
constexpr std::int64_t stamp_diff_ns(std::int64_t later, std::int64_t earlier) {
  return clamp_stamp(static_cast<__int128>(later) - earlier);
}
// stamp + delta, clamped.
constexpr std::int64_t stamp_add_ns(std::int64_t stamp, std::int64_t delta) { return clamp_stamp(static_cast<__int128>(stamp) + delta); }
// |a - b|, clamped.
constexpr std::int64_t stamp_distance_ns(std::int64_t a, std::int64_t b) {
  const std::int64_t d = stamp_diff_ns(a, b);
  return d < 0 ? -d : d;
}

// A duration in seconds, as a config gives it, in ns (rounded to the nearest): the one place a
// config's seconds become the ns the stages count in.
inline std::int64_t seconds_to_ns(double seconds) { return std::llround(seconds * 1e9); }

}  // namespace roadcast::core

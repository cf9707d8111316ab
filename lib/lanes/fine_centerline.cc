#include "lanes/fine_centerline.h"

#include <algorithm>
#include <cmath>

namespace roadcast::lanes {
namespace {

// The points at fractions 0, 1/(n-1), ..., 1 of the line's length.
map::Polyline resampled(const map::Polyline& line, std::size_t n) {
  const double total_m = map::length_m(line);
  map::Polyline out;
  out.reserve(n);
  std::size_t segment = 0;
  double start_m = 0.0;  // of the segment
  for (std::size_t i = 0; i < n; ++i) {
    const double at_m = total_m * static_cast<double>(i) / static_cast<double>(n - 1);
    while (segment + 2 < line.size() && start_m + map::distance_m(line[segment], line[segment + 1]) < at_m) {
      start_m += map::distance_m(line[segment], line[segment + 1]);
      ++segment;
    }
    const map::Point2 &a = line[segment], &b = line[segment + 1];
    const double length_m = map::distance_m(a, b);
    const double f = length_m > 0.0 ? std::clamp((at_m - start_m) / length_m, 0.0, 1.0) : 0.0;
    out.push_back({a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1])});
  }
  return out;
}

}  // namespace

map::Polyline fine_centerline(const map::Polyline& left, const map::Polyline& right, double resolution_m) {
  if (left.size() < 2 || right.size() < 2) return {};
  const double longer_m = std::max(map::length_m(left), map::length_m(right));
  const auto n = static_cast<std::size_t>(std::max(1.0, std::ceil(longer_m / resolution_m))) + 1;
  const map::Polyline l = resampled(left, n), r = resampled(right, n);
  map::Polyline center(n);
  for (std::size_t i = 0; i < n; ++i) center[i] = {(l[i][0] + r[i][0]) / 2.0, (l[i][1] + r[i][1]) / 2.0};
  return center;
}

}  // namespace roadcast::lanes

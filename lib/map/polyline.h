// Points and polylines of the map frame, in metres.
#pragma once

#include <array>
#include <cmath>
#include <vector>

namespace roadcast::map {

using Point2 = std::array<double, 2>;  // x, y in metres
using Polyline = std::vector<Point2>;

// Not std::hypot: its care for overflow costs a third of the map-based method's time, and map
// coordinates are bounded far below where squares overflow (MapConfig.max_coordinate_m).
inline double distance_m(const Point2& a, const Point2& b) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  return std::sqrt(dx * dx + dy * dy);
}

inline double length_m(const Polyline& line) {
  double total = 0.0;
  for (std::size_t i = 1; i < line.size(); ++i) total += distance_m(line[i - 1], line[i]);
  return total;
}

}  // namespace roadcast::map

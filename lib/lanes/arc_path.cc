#include "lanes/arc_path.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace roadcast::lanes {

ArcPath::ArcPath(const map::Polyline& points) {
  for (const map::Point2& p : points) {
    if (points_.empty() || map::distance_m(points_.back(), p) > 1e-9) points_.push_back(p);
  }
  if (points_.size() < 2) {
    points_.clear();
    return;
  }
  s_.assign(points_.size(), 0.0);
  for (std::size_t i = 1; i < points_.size(); ++i) {
    const double len = map::distance_m(points_[i - 1], points_[i]);
    s_[i] = s_[i - 1] + len;
    direction_.push_back({(points_[i][0] - points_[i - 1][0]) / len, (points_[i][1] - points_[i - 1][1]) / len});
    heading_rad_.push_back(std::atan2(direction_.back()[1], direction_.back()[0]));
  }
}

std::size_t ArcPath::segment_at(double s_m) const {
  const auto it = std::upper_bound(s_.begin(), s_.end(), s_m);
  const auto i = static_cast<std::size_t>(std::max<std::ptrdiff_t>(it - s_.begin() - 1, 0));
  return std::min(i, points_.size() - 2);
}

ArcPath::Frenet ArcPath::project(const map::Point2& p) const {
  Frenet best;
  double best_distance2 = std::numeric_limits<double>::infinity();
  const std::size_t last = points_.size() - 2;
  for (std::size_t i = 0; i <= last && !empty(); ++i) {
    const map::Point2 &a = points_[i], &b = points_[i + 1];
    const double dx = b[0] - a[0], dy = b[1] - a[1], len = s_[i + 1] - s_[i];
    double t = ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / (len * len);
    // Only the first and last segments reach past the path's ends.
    if (i > 0) t = std::max(t, 0.0);
    if (i < last) t = std::min(t, 1.0);
    const double ex = p[0] - (a[0] + t * dx), ey = p[1] - (a[1] + t * dy);
    const double distance2 = ex * ex + ey * ey;
    if (distance2 < best_distance2) {
      best_distance2 = distance2;
      best.s_m = s_[i] + t * len;
      best.d_m = (dx * (p[1] - a[1]) - dy * (p[0] - a[0])) / len;
    }
  }
  return best;
}

map::Point2 ArcPath::point_at(double s_m, double d_m) const {
  std::size_t i = segment_at(s_m);
  return point_at(s_m, d_m, i);
}

map::Point2 ArcPath::point_at(double s_m, double d_m, std::size_t& i) const {
  walk_to(s_m, i);
  const map::Point2& a = points_[i];
  const double ux = direction_[i][0], uy = direction_[i][1];
  const double along = s_m - s_[i];
  return {a[0] + ux * along - uy * d_m, a[1] + uy * along + ux * d_m};
}

}  // namespace roadcast::lanes

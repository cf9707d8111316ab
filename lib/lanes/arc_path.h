// A reference path of the map-based method: a polyline measured by arc length, on which a point is
// (s along it, d to its left) and back. Beyond its ends it goes on straight along its first or last
// segment, so a path a little short of the horizon still places every step.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

#include "map/polyline.h"

namespace roadcast::lanes {

class ArcPath {
 public:
  // Repeated points are dropped; fewer than two distinct points make an empty path.
  explicit ArcPath(const map::Polyline& points);

  bool empty() const { return points_.size() < 2; }
  double length_m() const { return empty() ? 0.0 : s_.back(); }
  const map::Polyline& points() const { return points_; }

  struct Frenet {
    double s_m = 0.0;  // along the path from its first point
    double d_m = 0.0;  // to its left, negative to its right
  };
  // The nearest point of the path (its straight extensions included).
  Frenet project(const map::Point2& p) const;
  map::Point2 point_at(double s_m, double d_m) const;
  // The same, for points laid out at growing s: `segment` is where the last one was (0 to start
  // with) and moves on with them, in place of a search per point.
  map::Point2 point_at(double s_m, double d_m, std::size_t& segment) const;
  // The path's direction at s, radians counter-clockwise from x, and as a unit vector.
  double heading_at(double s_m) const { return heading_rad_[segment_at(s_m)]; }
  map::Point2 direction_at(double s_m) const { return direction_[segment_at(s_m)]; }
  const map::Point2& segment_direction(std::size_t segment) const { return direction_[segment]; }

  // The segment s lies on (the first or last one beyond the ends): found, or walked on to from
  // `segment` as point_at does; and how far along that segment s is, 0 to 1.
  std::size_t segment_at(double s_m) const;
  void walk_to(double s_m, std::size_t& segment) const {
    while (segment + 2 < points_.size() && s_m > s_[segment + 1]) ++segment;
  }
  double fraction_on(std::size_t segment, double s_m) const {
    return std::clamp((s_m - s_[segment]) / (s_[segment + 1] - s_[segment]), 0.0, 1.0);
  }

 private:
  map::Polyline points_;
  std::vector<double> s_;  // arc length at each point
  // Per segment, worked out once: the method asks them of every lanelet near every agent.
  std::vector<map::Point2> direction_;
  std::vector<double> heading_rad_;
};

}  // namespace roadcast::lanes

#include "data/road_geometry.h"

#include <cmath>

namespace roadcast::data {

RoadGeometry::RoadGeometry(config::SyntheticConfig::RoadShape shape, double length_m, int lanes, double lane_width_m)
    : shape_(shape), length_m_(length_m), lanes_(lanes), lane_width_m_(lane_width_m), radius_m_(length_m / (2 * M_PI)) {}

double RoadGeometry::ahead_m(double from_s, double to_s) const {
  double d = to_s - from_s;
  if (ring() && d < 0) d += length_m_;
  return d;
}

WorldState RoadGeometry::to_world(double s_m, double d_m, double ds_mps, double dd_mps) const {
  if (!ring()) {
    // Travel along +x; left of travel is +y, lane 0 nearest y = 0.
    return {s_m, d_m, std::atan2(dd_mps, ds_mps), ds_mps, dd_mps};
  }
  // Counter-clockwise travel; the right of travel points outwards, so lane 0 is the outermost.
  const double phi = s_m / radius_m_;
  const double r = radius_m_ + (lanes_ * lane_width_m_ - d_m);
  const double tangential = ds_mps * r / radius_m_;
  const double radial = -dd_mps;
  const double c = std::cos(phi), s = std::sin(phi);
  const double vx = -s * tangential + c * radial;
  const double vy = c * tangential + s * radial;
  return {r * c, r * s, std::atan2(vy, vx), vx, vy};
}

}  // namespace roadcast::data

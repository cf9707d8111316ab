// Where a point of the synthetic road lies in the world: longitudinal position s along the road
// and lateral offset d (positive to the left of the direction of travel), to x, y.
#pragma once

#include "synthetic_config.pb.h"

namespace roadcast::data {

struct WorldState {
  double x_m, y_m, heading_rad, vx_mps, vy_mps;
};

class RoadGeometry {
 public:
  RoadGeometry(config::SyntheticConfig::RoadShape shape, double length_m, int lanes, double lane_width_m);

  bool ring() const { return shape_ == config::SyntheticConfig::RING; }
  double length_m() const { return length_m_; }
  int lanes() const { return lanes_; }  // lanes for motor vehicles, 0 the rightmost
  // A bike lane to the right of lane 0, for cyclists only; its index follows the motor lanes.
  int bike_lane() const { return lanes_; }
  double lane_centre_m(int lane) const { return lane == bike_lane() ? -0.5 * kBikeLaneWidthM : (lane + 0.5) * lane_width_m_; }
  static constexpr double kBikeLaneWidthM = 1.5;
  // Longitudinal distance from a to b in the direction of travel (wrapped on a ring).
  double ahead_m(double from_s, double to_s) const;
  // On a ring the inner edge is a circle of circumference length_m; lanes lie outside it. Speeds
  // in the world frame are larger than ds/dt by (radius + d) / radius there.
  WorldState to_world(double s_m, double d_m, double ds_mps, double dd_mps) const;

 private:
  config::SyntheticConfig::RoadShape shape_;
  double length_m_;
  int lanes_;
  double lane_width_m_;
  double radius_m_;
};

}  // namespace roadcast::data

// The lateral motion of a map-based path: a quintic in time that takes the agent from its lateral
// offset d0 and lateral speed v0 (no lateral acceleration) onto the path's centerline (offset,
// speed and acceleration 0) at time T, and keeps it there after: the jerk-minimal move Autoware's
// map_based_prediction makes in the path's Frenet frame.
#pragma once

namespace roadcast::lanes {

class LateralQuintic {
 public:
  LateralQuintic(double d0_m, double v0_mps, double duration_s);
  double offset_m(double t_s) const;

 private:
  double d0_, v0_, a3_ = 0.0, a4_ = 0.0, a5_ = 0.0, duration_s_;
};

}  // namespace roadcast::lanes

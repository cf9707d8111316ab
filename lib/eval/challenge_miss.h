// The miss of INTERACTION's prediction challenge: a mode's final position misses when, in the
// frame of the true final heading, its lateral error is over 1 m or its longitudinal error is over
// a bound that grows with the true final speed (1 m below 1.4 m/s, linearly to 2 m at 11 m/s, 2 m
// above). A window misses when every one of its K modes does.
//
// The truth's final heading and speed are the recorded ones where the recording has them
// (INTERACTION's vehicles: psi_rad, vx and vy), as the challenge's own scoring takes them; else
// they are read from its last two recorded positions (at 1.4 m/s and more a step moves 0.14 m, so
// the direction is defined). Below 1.4 m/s both bounds are 1 m and no heading is needed: the mode
// misses outside the 1 m circle, the square's inscribed one, which counts a miss wherever the
// square would in any heading.
#pragma once

#include <limits>

#include <Eigen/Core>

namespace roadcast::eval {

class ChallengeMiss {
 public:
  // The truth's positions, `step_s` apart, and its final heading and speed where recorded (NaN
  // where not: then from the last two positions).
  ChallengeMiss(const Eigen::Matrix2Xd& future_m, double step_s, double final_heading_rad = std::numeric_limits<double>::quiet_NaN(),
                double final_speed_mps = std::numeric_limits<double>::quiet_NaN());
  // Whether a final position `error` (predicted minus true, world frame) away misses.
  bool misses(const Eigen::Vector2d& error_m) const;
  double longitudinal_bound_m() const { return longitudinal_bound_m_; }

  static double longitudinal_bound_m(double speed_mps);

 private:
  static constexpr double kLateralBoundM = 1.0;
  static constexpr double kSlowMps = 1.4;
  static constexpr double kFastMps = 11.0;

  Eigen::Vector2d heading_;  // unit, along the truth's final motion; zero below kSlowMps
  double longitudinal_bound_m_ = kLateralBoundM;
};

}  // namespace roadcast::eval

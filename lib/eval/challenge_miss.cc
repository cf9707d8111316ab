#include "eval/challenge_miss.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace roadcast::eval {

double ChallengeMiss::longitudinal_bound_m(double speed_mps) {
  const double share = std::clamp((speed_mps - kSlowMps) / (kFastMps - kSlowMps), 0.0, 1.0);
  return kLateralBoundM + share * (2.0 - kLateralBoundM);
}

ChallengeMiss::ChallengeMiss(const Eigen::Matrix2Xd& future_m, double step_s, double final_heading_rad, double final_speed_mps)
    : heading_(Eigen::Vector2d::Zero()) {
  if (future_m.cols() < 2 || !(step_s > 0)) throw std::invalid_argument("ChallengeMiss: two true positions and a step are needed");
  const Eigen::Vector2d last_step_m = future_m.col(future_m.cols() - 1) - future_m.col(future_m.cols() - 2);
  const double speed_mps = std::isfinite(final_speed_mps) ? final_speed_mps : last_step_m.norm() / step_s;
  longitudinal_bound_m_ = longitudinal_bound_m(speed_mps);
  if (speed_mps < kSlowMps) return;
  if (std::isfinite(final_heading_rad)) {
    heading_ = {std::cos(final_heading_rad), std::sin(final_heading_rad)};
  } else if (last_step_m.norm() > 0.0) {
    heading_ = last_step_m.normalized();
  }
}

bool ChallengeMiss::misses(const Eigen::Vector2d& error_m) const {
  if (heading_.isZero()) return error_m.norm() > kLateralBoundM;
  const double longitudinal_m = heading_.dot(error_m);
  const double lateral_m = heading_.x() * error_m.y() - heading_.y() * error_m.x();
  return std::abs(lateral_m) > kLateralBoundM || std::abs(longitudinal_m) > longitudinal_bound_m_;
}

}  // namespace roadcast::eval

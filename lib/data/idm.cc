#include "data/idm.h"

#include <algorithm>
#include <cmath>

namespace roadcast::data {

double idm_acceleration(const IdmParameters& p, double speed_mps, double gap_m, double closing_mps) {
  const double free = 1.0 - std::pow(speed_mps / p.desired_speed_mps, 4);
  double interaction = 0.0;
  if (std::isfinite(gap_m)) {
    const double desired_gap =
        p.min_gap_m +
        std::max(0.0, speed_mps * p.time_headway_s + speed_mps * closing_mps / (2.0 * std::sqrt(p.max_accel_mps2 * p.comfort_decel_mps2)));
    const double ratio = desired_gap / std::max(gap_m, 0.01);
    interaction = ratio * ratio;
  }
  return std::clamp(p.max_accel_mps2 * (free - interaction), -kMaxBrakingMps2, p.max_accel_mps2);
}

}  // namespace roadcast::data

// The Intelligent Driver Model (Treiber, Hennecke, Helbing 2000): car-following acceleration.
#pragma once

#include <limits>

namespace roadcast::data {

struct IdmParameters {
  double desired_speed_mps = 25.0;
  double time_headway_s = 1.5;
  double max_accel_mps2 = 1.4;
  double comfort_decel_mps2 = 2.0;
  double min_gap_m = 2.0;
};

// Physical braking limit of the simulation: no demand exceeds it.
inline constexpr double kMaxBrakingMps2 = 9.0;
inline constexpr double kFreeRoad = std::numeric_limits<double>::infinity();

// gap_m: bumper-to-bumper distance to the leader (kFreeRoad without one); closing_mps: own speed
// minus the leader's. Clamped to [-kMaxBrakingMps2, max_accel_mps2].
double idm_acceleration(const IdmParameters& p, double speed_mps, double gap_m, double closing_mps);

}  // namespace roadcast::data

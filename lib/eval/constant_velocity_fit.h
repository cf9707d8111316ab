// The constant-velocity baselines fitted on the training windows only: the k (steps the velocity is
// averaged over) of lowest ADE, and for any k the uncertainty sigma(t) = s0 + g t that fits its
// errors (per step the maximum-likelihood isotropic sigma, then a least-squares line through them).
#pragma once

#include <cstdint>
#include <vector>

#include "data/trajectory_window.h"
#include "forecast/constant_velocity_predictor.h"

namespace roadcast::eval {

struct ConstantVelocityFit {
  forecast::ConstantVelocityParameters best;  // k of lowest training ADE, its sigma fitted
  std::vector<double> train_ade_m;            // by k = 1 .. max_k
};

// max_k is capped at observed steps - 1. Throws std::invalid_argument without windows.
ConstantVelocityFit fit_constant_velocity(const std::vector<data::TrajectoryWindow>& train, std::int64_t step_ns, int max_k);

// Only the sigma line for a given k.
forecast::ConstantVelocityParameters fit_constant_velocity_sigma(const std::vector<data::TrajectoryWindow>& train, std::int64_t step_ns,
                                                                 int k);

// At most `at_most` windows spread evenly over the list (0: all), so fits over huge training sets
// stay quick yet span every scene.
std::vector<data::TrajectoryWindow> spread_sample(const std::vector<data::TrajectoryWindow>& windows, std::size_t at_most);

}  // namespace roadcast::eval

// What a trajectory predictor is: from an agent's observed track, a bivariate Gaussian over its
// position at each future step, in the world frame. The services hold one behind this interface,
// so a learned model replaces the baseline without touching the DDS shell.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <vector>

#include "forecast/agent_history.h"

namespace roadcast::forecast {

struct GaussianStep {
  double mean_x_m = 0.0;
  double mean_y_m = 0.0;
  double sigma_x_m = 0.0;
  double sigma_y_m = 0.0;
  double rho = 0.0;
};

struct TrajectoryRequest {
  std::int64_t step_ns = 100'000'000;  // forecast step length
  int steps = 30;                      // horizon in steps
};

class TrajectoryPredictor {
 public:
  virtual ~TrajectoryPredictor() = default;
  virtual std::string method() const = 0;
  // Observed samples an agent needs before it gets a forecast.
  virtual std::size_t min_observed() const = 0;
  // For each track its forecast, or nullopt when the track does not suffice. All agents of a frame
  // come in one call, so a learned model runs them through its network in one batched pass.
  virtual std::vector<std::optional<std::vector<GaussianStep>>> predict(
      const std::vector<const std::deque<TrackSample>*>& tracks, const TrajectoryRequest& request) = 0;
};

}  // namespace roadcast::forecast

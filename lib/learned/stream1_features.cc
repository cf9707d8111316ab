#include "learned/stream1_features.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace roadcast::learned {

int encoder_steps(const Stream1Geometry& g) { return (g.observed_steps - 1) / std::max(g.steps_per_input, 1); }

int stream1_input_size(const Stream1Geometry& g) { return kStream1StepFeatures * g.steps_per_input; }

Stream1Observation observe(const Eigen::Matrix2Xd& observed_m, const Stream1Geometry& g) {
  if (observed_m.cols() != g.observed_steps || g.observed_steps < 2) {
    throw std::invalid_argument("stream 1 observes " + std::to_string(g.observed_steps) + " positions (at least 2), got " +
                                std::to_string(observed_m.cols()));
  }
  if (g.steps_per_input < 1 || g.steps_per_input > g.observed_steps - 1) {
    throw std::invalid_argument("stream 1: steps_per_input " + std::to_string(g.steps_per_input) + " is not 1 to observed_steps - 1 (" +
                                std::to_string(g.observed_steps - 1) + ")");
  }
  Stream1Observation o{forecast::AgentFrameTransform::from_positions(observed_m, g.heading_steps), {}, {}};
  const Eigen::Index n = observed_m.cols();
  Eigen::Matrix2Xd local(2, n);
  for (Eigen::Index t = 0; t < n; ++t) local.col(t) = o.frame.to_agent(observed_m.col(t));
  // Column-major, the features of consecutive steps stacked are the encoder's wider inputs.
  const Eigen::Index steps = encoder_steps(g), first = n - steps * g.steps_per_input;
  Eigen::MatrixXd features(kStream1StepFeatures, steps * g.steps_per_input);
  for (Eigen::Index t = first; t < n; ++t) features.col(t - first) << local.col(t), local.col(t) - local.col(t - 1);
  o.inputs = features.reshaped(stream1_input_size(g), steps);
  const Eigen::Index k = std::min<Eigen::Index>(std::max(g.velocity_steps, 1), n - 1);
  o.velocity_mps = (local.col(n - 1) - local.col(n - 1 - k)) / (static_cast<double>(k) * g.step_s);
  return o;
}

double reference_time_s(const Stream1Geometry& g, int step) { return g.residual ? static_cast<double>(step + 1) * g.step_s : 0.0; }

Eigen::Vector2d reference_m(const Stream1Observation& o, const Stream1Geometry& g, int step) {
  return o.velocity_mps * reference_time_s(g, step);
}

}  // namespace roadcast::learned

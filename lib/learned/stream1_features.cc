#include "learned/stream1_features.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace roadcast::learned {

const Stream1Geometry& checked_geometry(const Stream1Geometry& g) {
  if (g.observed_steps < 2) throw std::invalid_argument("stream 1 needs at least 2 observed steps");
  if (g.steps_per_input < 1 || g.steps_per_input > g.observed_steps - 1) {
    throw std::invalid_argument("stream 1: steps_per_input " + std::to_string(g.steps_per_input) + " is not 1 to observed_steps - 1 (" +
                                std::to_string(g.observed_steps - 1) + ")");
  }
  return g;
}

int encoder_steps(const Stream1Geometry& g) { return (g.observed_steps - 1) / std::max(g.steps_per_input, 1); }

int stream1_input_size(const Stream1Geometry& g) { return kStream1StepFeatures * g.steps_per_input; }

Stream1Observation observe(const Eigen::Matrix2Xd& observed_m, const Stream1Geometry& g) {
  if (observed_m.cols() != checked_geometry(g).observed_steps) {
    throw std::invalid_argument("stream 1 observes " + std::to_string(g.observed_steps) + " positions, got " +
                                std::to_string(observed_m.cols()));
  }
  Stream1Observation o{forecast::AgentFrameTransform::from_positions(observed_m, g.heading_steps), {}, {}};
  const Eigen::Index n = observed_m.cols();
  Eigen::Matrix2Xd local(2, n);
  for (Eigen::Index t = 0; t < n; ++t) local.col(t) = o.frame.to_agent(observed_m.col(t));
  // Column-major, the features of consecutive steps stacked are the encoder's wider inputs: they
  // are written one step a column into the inputs' storage.
  const Eigen::Index steps = encoder_steps(g), first = n - steps * g.steps_per_input;
  o.inputs.resize(stream1_input_size(g), steps);
  Eigen::Map<Eigen::MatrixXd> features(o.inputs.data(), kStream1StepFeatures, steps * g.steps_per_input);
  for (Eigen::Index t = first; t < n; ++t) features.col(t - first) << local.col(t), local.col(t) - local.col(t - 1);
  const Eigen::Index k = std::min<Eigen::Index>(std::max(g.velocity_steps, 1), n - 1);
  o.velocity_mps = (local.col(n - 1) - local.col(n - 1 - k)) / (static_cast<double>(k) * g.step_s);
  return o;
}

double reference_time_s(const Stream1Geometry& g, int step) { return g.residual ? static_cast<double>(step + 1) * g.step_s : 0.0; }

Eigen::Vector2d reference_m(const Stream1Observation& o, const Stream1Geometry& g, int step) {
  return o.velocity_mps * reference_time_s(g, step);
}

}  // namespace roadcast::learned

#include "learned/stream1_features.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace roadcast::learned {

Stream1Observation observe(const Eigen::Matrix2Xd& observed_m, const Stream1Geometry& g) {
  if (observed_m.cols() != g.observed_steps || g.observed_steps < 2) {
    throw std::invalid_argument("stream 1 observes " + std::to_string(g.observed_steps) + " positions (at least 2), got " +
                                std::to_string(observed_m.cols()));
  }
  Stream1Observation o{forecast::AgentFrameTransform::from_positions(observed_m, g.heading_steps), {}, {}};
  const Eigen::Index n = observed_m.cols();
  Eigen::Matrix2Xd local(2, n);
  for (Eigen::Index t = 0; t < n; ++t) local.col(t) = o.frame.to_agent(observed_m.col(t));
  o.inputs.resize(kStream1InputSize, n - 1);
  for (Eigen::Index t = 1; t < n; ++t) {
    o.inputs.col(t - 1) << local.col(t), local.col(t) - local.col(t - 1);
  }
  const Eigen::Index k = std::min<Eigen::Index>(std::max(g.velocity_steps, 1), n - 1);
  o.velocity_mps = (local.col(n - 1) - local.col(n - 1 - k)) / (static_cast<double>(k) * g.step_s);
  return o;
}

Eigen::Vector2d reference_m(const Stream1Observation& o, const Stream1Geometry& g, int step) {
  if (!g.residual) return Eigen::Vector2d::Zero();
  return o.velocity_mps * (static_cast<double>(step + 1) * g.step_s);
}

}  // namespace roadcast::learned

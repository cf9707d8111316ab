#include "learned/stream1_sample.h"

#include <stdexcept>

namespace roadcast::learned {

std::vector<Stream1Sample> make_stream1_samples(const std::vector<data::TrajectoryWindow>& windows, const Stream1Geometry& g) {
  std::vector<Stream1Sample> out;
  out.reserve(windows.size());
  for (const data::TrajectoryWindow& w : windows) {
    if (w.future_m.cols() != g.predicted_steps) throw std::invalid_argument("stream 1 sample: window of another horizon");
    Stream1Sample s{observe(w.observed_m, g, w.neighbours_m), Eigen::Matrix2Xd(2, g.predicted_steps)};
    for (int t = 0; t < g.predicted_steps; ++t) s.target_m.col(t) = s.observation.frame.to_agent(w.future_m.col(t));
    out.push_back(std::move(s));
  }
  return out;
}

Stream1Sample without_neighbours(const Stream1Sample& sample, const Stream1Geometry& g) {
  Stream1Sample alone = sample;
  const Eigen::Index track_rows = kStream1StepFeatures * g.steps_per_input;
  alone.observation.inputs.bottomRows(alone.observation.inputs.rows() - track_rows).setZero();
  return alone;
}

Stream1Sample mirrored(const Stream1Sample& sample, const Stream1Geometry& g) {
  Stream1Sample m = sample;
  for (int r = 0; r < m.observation.inputs.rows(); ++r) {
    if (lateral_input(g, r)) m.observation.inputs.row(r) *= -1.0;
  }
  m.observation.velocity_mps.y() *= -1.0;
  m.target_m.row(1) *= -1.0;
  if (m.cluster_centre_m.cols() > 0) m.cluster_centre_m.row(1) *= -1.0;
  return m;
}

}  // namespace roadcast::learned

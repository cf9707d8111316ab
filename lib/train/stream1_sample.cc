#include "train/stream1_sample.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace roadcast::train {

std::vector<Stream1Sample> make_stream1_samples(const std::vector<data::TrajectoryWindow>& windows, const inference::Stream1Geometry& g) {
  std::vector<Stream1Sample> out;
  out.reserve(windows.size());
  for (const data::TrajectoryWindow& w : windows) {
    if (w.future_m.cols() != g.predicted_steps) throw std::invalid_argument("stream 1 sample: window of another horizon");
    Stream1Sample s{inference::observe(w.observed_m, g, w.neighbours_m), Eigen::Matrix2Xd(2, g.predicted_steps)};
    for (int t = 0; t < g.predicted_steps; ++t) s.target_m.col(t) = s.observation.frame.to_agent(w.future_m.col(t));
    out.push_back(std::move(s));
  }
  return out;
}

Stream1Sample without_neighbours(const Stream1Sample& sample, const inference::Stream1Geometry& g) {
  Stream1Sample alone = sample;
  const Eigen::Index track_rows = inference::kStream1StepFeatures * g.steps_per_input;
  alone.observation.inputs.bottomRows(alone.observation.inputs.rows() - track_rows).setZero();
  return alone;
}

Stream1Sample mirrored(const Stream1Sample& sample, const inference::Stream1Geometry& g) {
  Stream1Sample m = sample;
  for (int r = 0; r < m.observation.inputs.rows(); ++r) {
    if (inference::lateral_input(g, r)) m.observation.inputs.row(r) *= -1.0;
  }
  m.observation.velocity_mps.y() *= -1.0;
  m.target_m.row(1) *= -1.0;
  if (m.cluster_centre_m.cols() > 0) m.cluster_centre_m.row(1) *= -1.0;
  return m;
}

inference::Stream1Normalization fit_normalization(const std::vector<Stream1Sample>& samples, const inference::Stream1Geometry& geometry) {
  if (samples.empty()) throw std::invalid_argument("fit_normalization: no samples");
  const Eigen::Index features = samples.front().observation.inputs.rows();
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(features), sq = sum;
  double count = 0, out_sq = 0, out_count = 0;
  for (const Stream1Sample& sample : samples) {
    const inference::Stream1Observation& o = sample.observation;
    sum += o.inputs.rowwise().sum();
    sq += o.inputs.cwiseAbs2().rowwise().sum();
    count += static_cast<double>(o.inputs.cols());
    for (int s = 0; s < geometry.predicted_steps; ++s) {
      out_sq += (sample.target_m.col(s) - inference::reference_m(o, geometry, s)).squaredNorm();
      out_count += 2;
    }
  }
  inference::Stream1Normalization n;
  n.input_mean = sum / count;
  // A constant feature (the last position is always the origin) keeps std 1 rather than 0.
  n.input_std = (sq / count - n.input_mean.cwiseAbs2()).cwiseMax(0).cwiseSqrt().unaryExpr([](double v) { return v > 1e-9 ? v : 1.0; });
  n.output_scale_m = std::max(std::sqrt(out_sq / out_count), 1e-3);
  return n;
}

}  // namespace roadcast::train

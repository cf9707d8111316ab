#include "train/stream1_sample.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace roadcast::train {

std::vector<Stream1Sample> make_stream1_samples(const std::vector<data::TrajectoryWindow>& windows, const inference::Stream1Geometry& g,
                                                const WindowLanes& lanes) {
  std::vector<Stream1Sample> out;
  out.reserve(windows.size());
  for (const data::TrajectoryWindow& w : windows) {
    if (w.future_m.cols() != g.predicted_steps) throw std::invalid_argument("stream 1 sample: window of another horizon");
    Stream1Sample s{inference::observe(w.observed_m, g, w.neighbours_m), Eigen::Matrix2Xd(2, g.predicted_steps)};
    for (int t = 0; t < g.predicted_steps; ++t) s.target_m.col(t) = s.observation.frame.to_agent(w.future_m.col(t));
    if (const inference::Stream1Lanes* at = lanes ? lanes(w) : nullptr) {
      at->add_to(s.observation, w.observed_m, g, lanes::MapBasedPredictor::follows_lanes(w.cls));
    }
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
  for (int r = 0; r < m.observation.lanes.size(); ++r) {
    if (inference::lateral_lane_input(g, r)) m.observation.lanes(r) *= -1.0;
  }
  m.observation.velocity_mps.y() *= -1.0;
  m.target_m.row(1) *= -1.0;
  if (m.cluster_centre_m.cols() > 0) m.cluster_centre_m.row(1) *= -1.0;
  return m;
}

namespace {

// The lanes' scale: a path's point q, x and y alike, by the RMS of that point's coordinates over
// every path there is (the slots' presence and probabilities as they are). One scale for both
// axes, and none for an empty slot: its zeros stay zeros, a lateral offset keeps its size against
// the distance ahead (scaled apart, a lane change's rare offsets of metres read as tens of
// sigmas of lane follow's near-zero ones), and mirroring still negates y alone.
void lane_normalization(const std::vector<Stream1Sample>& samples, const inference::Stream1Geometry& g,
                        inference::Stream1Normalization& n) {
  const int rows = inference::lane_input_size(g);
  n.lane_mean = Eigen::VectorXd::Zero(rows);
  n.lane_std = Eigen::VectorXd::Ones(rows);
  Eigen::VectorXd sq = Eigen::VectorXd::Zero(g.lane_points);
  double paths = 0;
  for (const Stream1Sample& sample : samples) {
    const Eigen::VectorXd& l = sample.observation.lanes;
    for (int p = 0; p < g.lane_paths; ++p) {
      if (!(l(inference::lane_slot_row(g, p)) > 0.5)) continue;
      paths += 1;
      for (int q = 0; q < g.lane_points; ++q) sq(q) += l.segment<2>(inference::lane_point_row(g, p, q)).squaredNorm() / 2;
    }
  }
  if (paths == 0) return;
  for (int p = 0; p < g.lane_paths; ++p) {
    for (int q = 0; q < g.lane_points; ++q) {
      n.lane_std.segment<2>(inference::lane_point_row(g, p, q)).setConstant(std::max(std::sqrt(sq(q) / paths), 1e-3));
    }
  }
}

}  // namespace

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
  lane_normalization(samples, geometry, n);
  n.output_scale_m = std::max(std::sqrt(out_sq / out_count), 1e-3);
  return n;
}

}  // namespace roadcast::train

// The spectral-cluster regularizer's targets for stream 1 samples (training only): per sample and
// future step, the centre and per-axis spread of the true future positions of the agent's
// cluster, in the sample's agent frame. Clusters are made within each component of the last
// observed DGG from stream 2's forecast spectral coordinates: by spectral bisection on the Fiedler
// coordinate (our reading), or by k-means on all k coordinates (the paper's spectral clustering;
// train_config.proto says both).
#pragma once

#include <functional>
#include <vector>

#include "core/scene.h"
#include "data/trajectory_window.h"
#include "graph_config.pb.h"
#include "train/stream1_sample.h"
#include "train_config.pb.h"

namespace roadcast::train {

// Stream 2's forecast of windows[window]'s agent's k spectral coordinates (k x steps, row 1 the
// Fiedler coordinate); last_observed is its row of the last observed graph's embedding (what
// persistence holds).
using SpectralForecast = std::function<Eigen::MatrixXd(std::size_t window, const Eigen::VectorXd& last_observed, int steps)>;
SpectralForecast persistence_spectral_forecast();

struct ClusterTargetStats {
  std::size_t samples = 0;
  std::size_t steps_with_target = 0;  // sample-steps whose cluster has two agents or more
  double mean_cluster_size = 0.0;     // over those
};

// samples[i] was made from windows[i]; windows come from `scenes`. Sets each sample's cluster
// targets (left empty where no step has a cluster of two).
ClusterTargetStats attach_cluster_targets(std::vector<Stream1Sample>& samples, const std::vector<data::TrajectoryWindow>& windows,
                                          const std::vector<core::Scene>& scenes, const config::GraphConfig& graph,
                                          const config::SpectrumConfig& spectrum, const SpectralForecast& forecast,
                                          const config::SpectralRegularizationConfig& clustering = {});

}  // namespace roadcast::train

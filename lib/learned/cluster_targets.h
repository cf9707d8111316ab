// The spectral-cluster regularizer's targets for stream 1 samples (training only): per sample and
// future step, the centre and per-axis spread of the true future positions of the agent's
// cluster, in the sample's agent frame. Clusters come from spectral bisection of the last observed
// DGG's components on the forecast Fiedler coordinates (train_config.proto says why).
#pragma once

#include <functional>
#include <vector>

#include "core/scene.h"
#include "data/trajectory_window.h"
#include "graph_config.pb.h"
#include "learned/stream1_sample.h"

namespace roadcast::learned {

// Stream 2's forecast of the Fiedler coordinate of windows[window]'s agent at each future step;
// last_observed_fiedler is its coordinate in the last observed graph (what persistence holds).
using FiedlerForecast = std::function<Eigen::VectorXd(std::size_t window, double last_observed_fiedler, int steps)>;
FiedlerForecast persistence_fiedler_forecast();

struct ClusterTargetStats {
  std::size_t samples = 0;
  std::size_t steps_with_target = 0;  // sample-steps whose cluster has two agents or more
  double mean_cluster_size = 0.0;     // over those
};

// samples[i] was made from windows[i]; windows come from `scenes`. Sets each sample's cluster
// targets (left empty where no step has a cluster of two).
ClusterTargetStats attach_cluster_targets(std::vector<Stream1Sample>& samples,
                                          const std::vector<data::TrajectoryWindow>& windows,
                                          const std::vector<core::Scene>& scenes, const config::GraphConfig& graph,
                                          const config::SpectrumConfig& spectrum, const FiedlerForecast& forecast);

}  // namespace roadcast::learned

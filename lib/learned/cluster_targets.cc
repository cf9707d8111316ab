#include "learned/cluster_targets.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <unordered_map>

#include "graph/spectrum.h"
#include "graph/traffic_graph.h"

namespace roadcast::learned {

FiedlerForecast persistence_fiedler_forecast() {
  return [](std::size_t, double last, int steps) { return Eigen::VectorXd::Constant(steps, last); };
}

namespace {

struct Member {
  std::size_t sample;
  int component;
  Eigen::VectorXd fiedler;  // forecast, per step
};

// World-frame mean and covariance of a cluster's true positions at one step.
struct ClusterMoments {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  Eigen::Matrix2d outer = Eigen::Matrix2d::Zero();
  int count = 0;
};

}  // namespace

ClusterTargetStats attach_cluster_targets(std::vector<Stream1Sample>& samples,
                                          const std::vector<data::TrajectoryWindow>& windows,
                                          const std::vector<core::Scene>& scenes, const config::GraphConfig& graph_config,
                                          const config::SpectrumConfig& spectrum_config, const FiedlerForecast& forecast) {
  if (samples.size() != windows.size()) throw std::invalid_argument("attach_cluster_targets: one sample per window");
  ClusterTargetStats stats;
  stats.samples = samples.size();
  if (windows.empty()) return stats;
  std::map<std::string, const core::Scene*> scene_of;
  for (const core::Scene& s : scenes) scene_of[s.name] = &s;
  // Agents whose windows start together in a scene share their future: they are clustered together.
  std::map<std::pair<std::string, std::int64_t>, std::vector<std::size_t>> groups;
  for (std::size_t k = 0; k < windows.size(); ++k) groups[{windows[k].scene, windows[k].first_index}].push_back(k);
  const int observed = static_cast<int>(windows.front().observed_m.cols());
  const int steps = static_cast<int>(windows.front().future_m.cols());
  double cluster_size_sum = 0;

  for (const auto& [key, members_of_group] : groups) {
    const auto scene = scene_of.find(key.first);
    if (scene == scene_of.end()) throw std::invalid_argument("attach_cluster_targets: window of unknown scene " + key.first);
    const core::Frame* last = scene->second->frame_at(key.second + observed - 1);
    if (last == nullptr) continue;
    const graph::TrafficGraph g = graph::build_traffic_graph(*last, graph_config);
    const graph::Spectrum spectrum = graph::compute_spectrum(g, spectrum_config);
    const Eigen::VectorXd fiedler = spectrum.agent_fiedler(g.size());
    std::unordered_map<core::AgentId, int> row_of;
    for (int r = 0; r < g.size(); ++r) row_of[g.ids[static_cast<std::size_t>(r)]] = r;
    std::vector<Member> members;
    for (std::size_t k : members_of_group) {
      const auto row = row_of.find(windows[k].agent);
      if (row == row_of.end()) continue;
      members.push_back({k, g.component_of[static_cast<std::size_t>(row->second)], forecast(k, fiedler[row->second], steps)});
    }
    for (const Member& m : members) {
      Stream1Sample& s = samples[m.sample];
      s.cluster_centre_m = Eigen::Matrix2Xd::Zero(2, steps);
      s.cluster_spread_m = Eigen::Matrix2Xd::Zero(2, steps);
      s.cluster_valid.assign(static_cast<std::size_t>(steps), false);
    }
    for (int t = 0; t < steps; ++t) {
      // Spectral bisection: a cluster is one sign of the Fiedler coordinate within one component.
      std::map<std::pair<int, bool>, ClusterMoments> clusters;
      auto key_of = [t](const Member& m) { return std::make_pair(m.component, m.fiedler[t] >= 0.0); };
      for (const Member& m : members) {
        ClusterMoments& c = clusters[key_of(m)];
        const Eigen::Vector2d p = windows[m.sample].future_m.col(t);
        c.sum += p;
        c.outer += p * p.transpose();
        ++c.count;
      }
      for (const Member& m : members) {
        const ClusterMoments& c = clusters[key_of(m)];
        if (c.count < 2) continue;
        const Eigen::Vector2d mean = c.sum / c.count;
        const Eigen::Matrix2d cov = c.outer / c.count - mean * mean.transpose();
        Stream1Sample& s = samples[m.sample];
        const Eigen::Matrix2d to_agent = s.observation.frame.rotation().transpose();
        const Eigen::Matrix2d local_cov = to_agent * cov * to_agent.transpose();
        s.cluster_centre_m.col(t) = s.observation.frame.to_agent(mean);
        s.cluster_spread_m.col(t) << std::sqrt(std::max(local_cov(0, 0), 0.0)), std::sqrt(std::max(local_cov(1, 1), 0.0));
        s.cluster_valid[static_cast<std::size_t>(t)] = true;
        ++stats.steps_with_target;
        cluster_size_sum += c.count;
      }
    }
  }
  for (Stream1Sample& s : samples) {
    if (std::find(s.cluster_valid.begin(), s.cluster_valid.end(), true) == s.cluster_valid.end()) {
      s.cluster_centre_m.resize(2, 0);
      s.cluster_spread_m.resize(2, 0);
      s.cluster_valid.clear();
    }
  }
  stats.mean_cluster_size = stats.steps_with_target > 0 ? cluster_size_sum / static_cast<double>(stats.steps_with_target) : 0.0;
  return stats;
}

}  // namespace roadcast::learned

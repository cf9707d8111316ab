#include "train/cluster_targets.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <unordered_map>

#include "cluster/kmeans.h"
#include "graph/spectrum.h"
#include "graph/traffic_graph.h"

namespace roadcast::train {

SpectralForecast persistence_spectral_forecast() {
  return [](std::size_t, const Eigen::VectorXd& last, int steps) { return Eigen::MatrixXd(last.replicate(1, steps)); };
}

namespace {

struct Member {
  std::size_t sample;
  int component;
  Eigen::MatrixXd coordinates;  // forecast, k x steps
};

// Per member, its cluster at future step t: (component, side or k-means label).
std::vector<std::pair<int, int>> clusters_at(const std::vector<Member>& members, int t, const config::SpectralRegularizationConfig& r,
                                             int k) {
  std::vector<std::pair<int, int>> out(members.size());
  if (r.clustering() == config::SpectralRegularizationConfig::BISECTION) {
    for (std::size_t i = 0; i < members.size(); ++i) out[i] = {members[i].component, members[i].coordinates(1, t) >= 0.0 ? 1 : 0};
    return out;
  }
  std::map<int, std::vector<std::size_t>> by_component;
  for (std::size_t i = 0; i < members.size(); ++i) by_component[members[i].component].push_back(i);
  const int wanted = r.clusters() > 0 ? r.clusters() : k;
  for (const auto& [component, rows] : by_component) {
    Eigen::MatrixXd points(static_cast<Eigen::Index>(rows.size()), k);
    for (std::size_t j = 0; j < rows.size(); ++j)
      points.row(static_cast<Eigen::Index>(j)) = members[rows[j]].coordinates.col(t).transpose();
    const auto labels = cluster::kmeans(points, std::min<int>(wanted, static_cast<int>(rows.size()))).labels;
    for (std::size_t j = 0; j < rows.size(); ++j) out[rows[j]] = {component, labels[j]};
  }
  return out;
}

// World-frame mean and covariance of a cluster's true positions at one step.
struct ClusterMoments {
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  Eigen::Matrix2d outer = Eigen::Matrix2d::Zero();
  int count = 0;
};

}  // namespace

ClusterTargetStats attach_cluster_targets(std::vector<Stream1Sample>& samples, const std::vector<data::TrajectoryWindow>& windows,
                                          const std::vector<core::Scene>& scenes, const config::GraphConfig& graph_config,
                                          const config::SpectrumConfig& spectrum_config, const SpectralForecast& forecast,
                                          const config::SpectralRegularizationConfig& clustering) {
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
    const graph::TrafficGraph g = graph::build_traffic_graph(*last, graph_config).value();
    const graph::Spectrum spectrum = graph::compute_spectrum(g, spectrum_config);
    const Eigen::MatrixXd embedding = spectrum.agent_embedding(g.size());
    if (embedding.cols() < 2) throw std::invalid_argument("attach_cluster_targets: clustering needs spectrum k of 2 or more");
    std::unordered_map<core::AgentId, int> row_of;
    for (int r = 0; r < g.size(); ++r) row_of[g.ids[static_cast<std::size_t>(r)]] = r;
    std::vector<Member> members;
    for (std::size_t k : members_of_group) {
      const auto row = row_of.find(windows[k].agent);
      if (row == row_of.end()) continue;
      Eigen::MatrixXd coordinates = forecast(k, embedding.row(row->second).transpose(), steps);
      if (coordinates.rows() != embedding.cols() || coordinates.cols() < steps) {
        throw std::invalid_argument("attach_cluster_targets: a spectral forecast of another width or horizon");
      }
      members.push_back({k, g.component_of[static_cast<std::size_t>(row->second)], std::move(coordinates)});
    }
    for (const Member& m : members) {
      Stream1Sample& s = samples[m.sample];
      s.cluster_centre_m = Eigen::Matrix2Xd::Zero(2, steps);
      s.cluster_spread_m = Eigen::Matrix2Xd::Zero(2, steps);
      s.cluster_valid.assign(static_cast<std::size_t>(steps), false);
    }
    for (int t = 0; t < steps; ++t) {
      const auto cluster_of = clusters_at(members, t, clustering, static_cast<int>(embedding.cols()));
      std::map<std::pair<int, int>, ClusterMoments> clusters;
      for (std::size_t i = 0; i < members.size(); ++i) {
        const Member& m = members[i];
        ClusterMoments& c = clusters[cluster_of[i]];
        const Eigen::Vector2d p = windows[m.sample].future_m.col(t);
        c.sum += p;
        c.outer += p * p.transpose();
        ++c.count;
      }
      for (std::size_t i = 0; i < members.size(); ++i) {
        const Member& m = members[i];
        const ClusterMoments& c = clusters[cluster_of[i]];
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

}  // namespace roadcast::train

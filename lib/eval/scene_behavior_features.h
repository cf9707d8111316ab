// The learned behavior classifier's features of every agent of a scene at the frames asked for,
// as the behavior service computes them live from the observed window's tracks of every agent
// seen throughout it; and theta' in both readings from the graph stage run over the scene, which
// the rule reads.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

#include "behavior/behavior_features.h"
#include "core/scene.h"
#include "inspect_config.pb.h"

namespace roadcast::eval {

// theta' of an agent at a frame in both readings; nullopt while undefined.
struct ObservedThetaRates {
  std::optional<double> distinct_neighbours;
  std::optional<double> weighted_degree;
};

class SceneBehaviorFeatures {
 public:
  // Runs the graph stage over the scene once (graph_stage: its graph, spectrum and degree config).
  SceneBehaviorFeatures(const core::Scene& scene, const config::InspectConfig& graph_stage, int observed_steps);

  // Features by agent of every agent seen on all observed_steps frames ending at last_index.
  std::unordered_map<core::AgentId, Eigen::VectorXd> at(std::int64_t last_index) const;
  // theta' of the agent at the frame (both readings unset where it is not defined).
  ObservedThetaRates theta_rates(std::int64_t frame_index, core::AgentId agent) const;

 private:
  const core::Scene& scene_;
  int observed_steps_;
  std::map<std::pair<std::int64_t, core::AgentId>, ObservedThetaRates> theta_;
};

}  // namespace roadcast::eval

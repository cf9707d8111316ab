#include "eval/scene_behavior_features.h"

#include "offline/graph_stage_run.h"

namespace roadcast::eval {

SceneBehaviorFeatures::SceneBehaviorFeatures(const core::Scene& scene, const config::InspectConfig& graph_stage, int observed_steps)
    : scene_(scene), observed_steps_(observed_steps) {
  for (const offline::ThetaRateSample& r : offline::run_graph_stage(scene, graph_stage).rates) {
    theta_[{r.frame_index, r.agent}] = {r.distinct_neighbours, r.weighted_degree};
  }
}

ObservedThetaRates SceneBehaviorFeatures::theta_rates(std::int64_t frame_index, core::AgentId agent) const {
  const auto t = theta_.find({frame_index, agent});
  return t == theta_.end() ? ObservedThetaRates{} : t->second;
}

std::unordered_map<core::AgentId, Eigen::VectorXd> SceneBehaviorFeatures::at(std::int64_t last_index) const {
  const std::vector<behavior::ObservedTrack> tracks = behavior::observed_tracks(scene_, last_index, observed_steps_);
  behavior::FeatureGeometry geometry;
  geometry.step_s = scene_.step_s();
  const Eigen::MatrixXd features = behavior::behavior_features(tracks, geometry);
  std::unordered_map<core::AgentId, Eigen::VectorXd> out;
  for (std::size_t i = 0; i < tracks.size(); ++i) out[tracks[i].id] = features.col(static_cast<Eigen::Index>(i));
  return out;
}

}  // namespace roadcast::eval

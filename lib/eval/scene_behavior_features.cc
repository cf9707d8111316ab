#include "eval/scene_behavior_features.h"

#include "offline/graph_stage_run.h"
#include "offline/style_accuracy.h"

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

std::vector<learned::BehaviorSample> style_samples(const std::vector<core::Scene>& scenes,
                                                   const std::map<std::string, std::map<core::AgentId, data::DriverStyle>>& styles,
                                                   const config::InspectConfig& graph_stage, int observed_steps, int stride) {
  std::vector<learned::BehaviorSample> out;
  for (const core::Scene& scene : scenes) {
    const auto scene_styles = styles.find(scene.name);
    if (scene_styles == styles.end() || scene.frames.empty()) continue;
    const SceneBehaviorFeatures features(scene, graph_stage, observed_steps);
    const std::int64_t first = scene.frames.front().index + observed_steps - 1, last = scene.frames.back().index;
    for (std::int64_t index = first; index <= last; index += stride) {
      for (auto& [agent, f] : features.at(index)) {
        const auto style = scene_styles->second.find(agent);
        if (style != scene_styles->second.end()) out.push_back({std::move(f), offline::label_of_style(style->second)});
      }
    }
  }
  return out;
}

}  // namespace roadcast::eval

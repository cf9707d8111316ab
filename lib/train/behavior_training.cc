#include "train/behavior_training.h"

#include <array>
#include <stdexcept>

#include <fmt/format.h>

#include "behavior/behavior_label.h"
#include "data/driver_style.h"
#include "eval/scene_behavior_features.h"
#include "offline/style_accuracy.h"
#include "train/behavior_task.h"

namespace roadcast::train {
namespace {

std::string class_shares(const std::vector<train::BehaviorSample>& samples) {
  std::array<std::size_t, behavior::kBehaviorClassCount> count{};
  for (const auto& s : samples) ++count[static_cast<std::size_t>(s.truth)];
  std::string out;
  for (int c = 0; c < behavior::kBehaviorClassCount; ++c) {
    out += fmt::format(
        "{}{} {:.0f} %", c == 0 ? "" : ", ", behavior::behavior_label_name(static_cast<behavior::BehaviorLabel>(c)),
        100.0 * static_cast<double>(count[static_cast<std::size_t>(c)]) / static_cast<double>(std::max<std::size_t>(samples.size(), 1)));
  }
  return out;
}

// Training samples of synthetic scenes: every agent with a known style at every stride-th frame
// that ends a full observed window, labelled by its style.
std::vector<BehaviorSample> style_samples(const std::vector<core::Scene>& scenes,
                                          const std::map<std::string, std::map<core::AgentId, data::DriverStyle>>& styles,
                                          const config::InspectConfig& graph_stage, int observed_steps, int stride) {
  std::vector<BehaviorSample> out;
  for (const core::Scene& scene : scenes) {
    const auto scene_styles = styles.find(scene.name);
    if (scene_styles == styles.end() || scene.frames.empty()) continue;
    const eval::SceneBehaviorFeatures features(scene, graph_stage, observed_steps);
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

}  // namespace

PreparedTraining prepare_behavior_training(const config::TrainConfig& config, const data::SelectedScenes& scenes) {
  const config::DatasetSelection& data = config.data();
  if (!data.path().empty()) {
    throw std::runtime_error(
        "the behavior classifier trains on synthetic scenes (their drivers' styles are the truth): leave data.path empty");
  }
  const config::BehaviorTrainConfig& b = config.behavior();
  config::DatasetSelection dense_selection = data;
  dense_selection.mutable_synthetic()->set_density_per_km_lane(b.dense_density_per_km_lane());
  dense_selection.mutable_synthetic()->clear_road_length_m();  // the density sets the length
  const data::SelectedScenes dense = data::select_scenes(dense_selection);

  PreparedTraining out;
  std::vector<train::BehaviorSample> train, validation;
  for (const data::SelectedScenes* side : {&scenes, &dense}) {
    auto t = style_samples(side->train, side->styles, b.graph_stage(), data.observed_steps(), b.sample_stride());
    auto v = style_samples(side->validation, side->styles, b.graph_stage(), data.observed_steps(), b.sample_stride());
    const std::string traffic = side == &dense ? fmt::format("dense scenes ({} per km and lane)", b.dense_density_per_km_lane())
                                               : "scenes of the data's synthetic config";
    out.notes.push_back(fmt::format("{}: {} training samples ({}), {} validation", traffic, t.size(), class_shares(t), v.size()));
    train.insert(train.end(), std::make_move_iterator(t.begin()), std::make_move_iterator(t.end()));
    validation.insert(validation.end(), std::make_move_iterator(v.begin()), std::make_move_iterator(v.end()));
  }
  if (train.empty()) throw std::runtime_error("behavior training: no agent is seen for data.observed_steps frames");
  inference::BehaviorClassifierModel model(b.hidden_size(), data.observed_steps(), scenes.step_s(), train::feature_scaling(train),
                                           config.schedule().seed());
  out.task = std::make_unique<train::BehaviorTask>(std::move(model), std::move(train), std::move(validation));
  out.label = "behavior";
  out.validation_loss_name = "cross_entropy";
  return out;
}

}  // namespace roadcast::train

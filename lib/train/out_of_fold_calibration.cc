#include "train/out_of_fold_calibration.h"

#include <algorithm>
#include <numeric>
#include <optional>
#include <stdexcept>

#include <fmt/format.h>

#include "eval/trajectory_evaluation.h"
#include "inference/stream1_model.h"
#include "train/scene_lanes.h"
#include "train/sigma_calibration.h"
#include "train/training_setup.h"

namespace roadcast::train {

std::vector<std::vector<std::size_t>> calibration_folds(const std::vector<core::Scene>& scenes, int folds) {
  if (folds < 2 || static_cast<std::size_t>(folds) > scenes.size()) {
    throw std::invalid_argument(
        fmt::format("calibration_folds {}: needs 2 or more and at most the {} training scenes", folds, scenes.size()));
  }
  std::vector<std::size_t> order(scenes.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return scenes[a].name < scenes[b].name; });
  std::vector<std::vector<std::size_t>> out(static_cast<std::size_t>(folds));
  for (std::size_t k = 0; k < order.size(); ++k) out[k % out.size()].push_back(order[k]);
  return out;
}

OutOfFoldCorrection out_of_fold_sigma_correction(const config::TrainConfig& config, const data::SelectedScenes& scenes,
                                                 const inference::Stream1Geometry& geometry, const FoldProgress& progress) {
  const int folds = config.stream1().calibration_folds();
  // The fold models are the final model's recipe to the letter, its constant-velocity reference too.
  config::TrainConfig fold_config = config;
  fold_config.mutable_stream1()->set_velocity_steps(geometry.velocity_steps);
  fold_config.mutable_stream1()->set_calibration_folds(0);
  const data::WindowOptions options = training_window_options(config);

  train::MahalanobisPool pool(geometry.predicted_steps);
  const auto dealt = calibration_folds(scenes.train, folds);
  std::optional<SceneLanes> lanes;
  if (geometry.lane_paths > 0) lanes.emplace(config, std::vector<const std::vector<core::Scene>*>{&scenes.train});
  for (std::size_t f = 0; f < dealt.size(); ++f) {
    data::SelectedScenes fold_scenes;
    fold_scenes.dataset = scenes.dataset;
    fold_scenes.validation = scenes.validation;
    std::vector<bool> in_fold(scenes.train.size(), false);
    for (const std::size_t k : dealt[f]) in_fold[k] = true;
    std::vector<core::Scene> held_out;
    for (std::size_t k = 0; k < scenes.train.size(); ++k) (in_fold[k] ? held_out : fold_scenes.train).push_back(scenes.train[k]);
    PreparedTraining prepared = prepare_training(fold_config, fold_scenes);
    train::Trainer trainer(fold_config.schedule(), *prepared.task);
    const train::TrainingResult result =
        trainer.train([&](const train::TrainingProgress& p) { progress(static_cast<int>(f), folds, p); }, [](const model::ModelFile&) {});
    inference::Stream1Model fold_model = inference::Stream1Model::from_file(result.best);
    pool.add(fold_model,
             train::make_stream1_samples(eval::windows_of(held_out, options), geometry, lanes ? lanes->by_window() : WindowLanes()));
  }
  return {pool.correction(), pool.windows()};
}

std::vector<std::string> calibrate(const config::TrainConfig& config, const data::SelectedScenes& scenes, train::TrainingTask& task,
                                   model::ModelFile& best, const FoldProgress& progress) {
  const int folds = config.stream1().calibration_folds();
  if (config.stream() != config::TrainConfig::STREAM1 || !config.stream1().calibrate_sigma() || folds == 0) return task.calibrate(best);
  const OutOfFoldCorrection c = out_of_fold_sigma_correction(config, scenes, inference::Stream1Model::from_file(best).geometry(), progress);
  const Eigen::VectorXd scale = train::apply_sigma_correction(best, c.factor);
  return {fmt::format(
      "sigma calibrated out of fold ({} folds of the {} training scenes, {} windows): x{:.2f} at the first step, x{:.2f} at the last",
      folds, scenes.train.size(), c.windows, scale(0), scale(scale.size() - 1))};
}

}  // namespace roadcast::train

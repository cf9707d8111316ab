#include "train/training_setup.h"

#include <cmath>
#include <map>
#include <optional>
#include <random>
#include <stdexcept>

#include <fmt/format.h>

#include "core/stamp.h"
#include "eval/constant_velocity_fit.h"
#include "eval/trajectory_evaluation.h"
#include "nn/model_file.h"
#include "train/behavior_training.h"
#include "train/cluster_targets.h"
#include "train/scene_embeddings.h"
#include "train/scene_lanes.h"
#include "train/stream1_task.h"
#include "train/stream2_task.h"

namespace roadcast::train {
namespace {

std::map<std::string, train::SceneEmbeddings> embeddings_of(const std::vector<core::Scene>& scenes, const config::GraphConfig& graph,
                                                            const config::SpectrumConfig& spectrum) {
  std::map<std::string, train::SceneEmbeddings> out;
  for (const core::Scene& s : scenes) out[s.name] = train::scene_embeddings(s, graph, spectrum);
  return out;
}

// Stream 2's forecast spectral coordinates for every window.
train::SpectralForecast learned_spectral_forecast(const std::string& path, const std::vector<data::TrajectoryWindow>& windows,
                                                  const std::vector<core::Scene>& scenes, const config::SpectralRegularizationConfig& r) {
  const model::ModelFile file = nn::read_model_file(path);
  auto model = std::make_shared<inference::Stream2Model>(inference::Stream2Model::from_file(file));
  if (model->k() != static_cast<int>(r.spectrum().k()) || model->k() < 2) {
    throw std::runtime_error(fmt::format("{}: stream 2 of k = {} does not fit the regularization's spectrum k = {} (needs 2 or more)", path,
                                         model->k(), r.spectrum().k()));
  }
  if (model->predicted_steps() < windows.front().future_m.cols() || model->observed_steps() > windows.front().observed_m.cols()) {
    throw std::runtime_error(path + ": stream 2's window does not fit these windows");
  }
  const auto samples = train::make_stream2_samples(windows, embeddings_of(scenes, r.graph(), r.spectrum()));
  auto forecasts = std::make_shared<std::vector<Eigen::MatrixXd>>(samples.size());
  std::vector<Eigen::MatrixXd> observed(samples.size());
  for (std::size_t k = 0; k < samples.size(); ++k) observed[k] = samples[k].observed.rightCols(model->observed_steps());
  constexpr std::size_t kBatch = 512;
  for (std::size_t start = 0; start < samples.size(); start += kBatch) {
    std::vector<const Eigen::MatrixXd*> batch;
    for (std::size_t k = start; k < std::min(samples.size(), start + kBatch); ++k) batch.push_back(&observed[k]);
    const auto out = model->forward(batch);
    for (std::size_t j = 0; j < batch.size(); ++j) {
      Eigen::MatrixXd f(model->k(), static_cast<Eigen::Index>(out.size()));
      for (std::size_t s = 0; s < out.size(); ++s) f.col(static_cast<Eigen::Index>(s)) = out[s].col(static_cast<Eigen::Index>(j));
      (*forecasts)[start + j] = std::move(f);
    }
  }
  return
      [forecasts](std::size_t window, const Eigen::VectorXd&, int steps) { return Eigen::MatrixXd((*forecasts)[window].leftCols(steps)); };
}

// The name Stream1Task::validate() gives the error a selection keeps the best model by.
std::string selection_error(config::Stream1TrainConfig::Selection s) {
  switch (s) {
    case config::Stream1TrainConfig::MOST_LIKELY_FDE:
      return "fde_m";
    case config::Stream1TrainConfig::MOST_LIKELY_ADE:
      return "ade_m";
    case config::Stream1TrainConfig::MIN_FDE:
      return "min_fde_m";
    case config::Stream1TrainConfig::VALIDATION_NLL:
      break;
  }
  return "";
}

nn::DecoderKind decoder_kind(config::Decoder d) { return d == config::DIRECT ? nn::DecoderKind::kDirect : nn::DecoderKind::kRecurrent; }

// Stream 1's geometry as the config asks it (velocity_steps 0: to be chosen on the training windows).
inference::Stream1Geometry stream1_geometry(const config::TrainConfig& config, double step_s) {
  const config::DatasetSelection& data = config.data();
  const auto& s1 = config.stream1();
  return {data.observed_steps(), data.predicted_steps(), step_s,
          s1.heading_steps(),    s1.velocity_steps(),    s1.residual_over_constant_velocity(),
          s1.steps_per_input(),  s1.neighbours(),        s1.neighbour_radius_m(),
          s1.lanes().paths(),    s1.lanes().points(),    s1.lanes().modes_on_paths()};
}

}  // namespace

data::WindowOptions training_window_options(const config::TrainConfig& config) {
  const config::DatasetSelection& data = config.data();
  const auto& s1 = config.stream1();
  const bool context = config.stream() == config::TrainConfig::STREAM1 && s1.neighbours() > 0;
  return {data.observed_steps(), data.predicted_steps(), data.window_stride(), context ? s1.neighbour_radius_m() : 0.0,
          context ? static_cast<std::size_t>(s1.neighbours()) : 0};
}

PreparedTraining prepare_training(const config::TrainConfig& config, const data::SelectedScenes& scenes) {
  if (config.stream() == config::TrainConfig::BEHAVIOR) return prepare_behavior_training(config, scenes);
  const config::DatasetSelection& data = config.data();
  const double step_s = scenes.step_s();
  const std::int64_t step_ns = core::seconds_to_ns(step_s);
  const data::WindowOptions options = training_window_options(config);
  const auto train_windows = eval::windows_of(scenes.train, options);
  const auto validation_windows =
      eval::spread_sample(eval::windows_of(scenes.validation, options), static_cast<std::size_t>(config.schedule().validation_windows()));
  if (train_windows.empty()) throw std::runtime_error("no training windows: the tracks are shorter than observed + predicted steps");
  PreparedTraining out;
  out.notes.push_back(fmt::format(
      "{}: {} training scenes ({} windows), {} validation scenes ({} windows used), {} irregular left out; step {} s", scenes.dataset,
      scenes.train.size(), train_windows.size(), scenes.validation.size(), validation_windows.size(), scenes.irregular_train, step_s));

  if (config.stream() == config::TrainConfig::STREAM2) {
    const auto& s2 = config.stream2();
    auto train = train::make_stream2_samples(train_windows, embeddings_of(scenes.train, s2.graph(), s2.spectrum()));
    auto validation = train::make_stream2_samples(validation_windows, embeddings_of(scenes.validation, s2.graph(), s2.spectrum()));
    const double persistence = train::Stream2Task::persistence_squared_error(validation);
    out.notes.push_back(
        fmt::format("stream 2 on k = {} spectral coordinates; persistence's validation MSE {:.5f}", s2.spectrum().k(), persistence));
    out.validation_metrics.emplace_back("persistence_mse", persistence);
    inference::Stream2Model model(static_cast<int>(s2.spectrum().k()), data.observed_steps(), data.predicted_steps(), step_s,
                                  s2.hidden_size(), decoder_kind(s2.decoder()), config.schedule().seed());
    out.task = std::make_unique<train::Stream2Task>(std::move(model), std::move(train), std::move(validation));
    out.label = "stream 2";
    out.validation_loss_name = "mse";
    return out;
  }

  const auto& s1 = config.stream1();
  if (s1.calibrate_sigma() && s1.calibration_folds() != 0 &&
      (s1.calibration_folds() < 2 || static_cast<std::size_t>(s1.calibration_folds()) > scenes.train.size())) {
    throw std::runtime_error(
        fmt::format("stream1.calibration_folds {}: 0, or 2 up to the {} training scenes", s1.calibration_folds(), scenes.train.size()));
  }
  inference::Stream1Geometry geometry = stream1_geometry(config, step_s);
  if (geometry.velocity_steps == 0) {
    const auto fit = eval::fit_constant_velocity(eval::spread_sample(train_windows, 20000), step_ns, 10);
    geometry.velocity_steps = fit.best.velocity_steps;
    out.notes.push_back(fmt::format("constant-velocity reference: k = {} (lowest training ADE, {:.3f} m)", geometry.velocity_steps,
                                    fit.train_ade_m[static_cast<std::size_t>(geometry.velocity_steps - 1)]));
  }
  std::optional<SceneLanes> lanes;
  if (geometry.lane_paths > 0) {
    lanes.emplace(config, std::vector<const std::vector<core::Scene>*>{&scenes.train, &scenes.validation});
    out.notes.push_back(fmt::format("lanes: the map-based method's {} most likely paths, {} points each; {}", geometry.lane_paths,
                                    geometry.lane_points, lanes->summary()));
  }
  const WindowLanes lanes_of = lanes ? lanes->by_window() : WindowLanes();
  auto train = train::make_stream1_samples(train_windows, geometry, lanes_of);
  const auto& r = s1.regularization();
  if (r.enabled()) {
    const bool learned_s2 = r.stream2() == config::SpectralRegularizationConfig::LEARNED;
    const train::SpectralForecast forecast =
        learned_s2 ? learned_spectral_forecast(r.stream2_model(), train_windows, scenes.train, r) : train::persistence_spectral_forecast();
    const auto stats = train::attach_cluster_targets(train, train_windows, scenes.train, r.graph(), r.spectrum(), forecast, r);
    out.notes.push_back(
        fmt::format("spectral-cluster regularization ({}, b1 {}, b2 {}, stream 2: {}): {} of {} sample-steps in a "
                    "cluster of two or more (mean size {:.1f})",
                    config::SpectralRegularizationConfig::Clustering_Name(r.clustering()), r.b1(), r.b2(),
                    learned_s2 ? r.stream2_model() : "persistence", stats.steps_with_target,
                    stats.samples * static_cast<std::size_t>(geometry.predicted_steps), stats.mean_cluster_size));
  }
  const inference::Stream1Network network{s1.hidden_size(), s1.modes(), decoder_kind(s1.decoder()), s1.lanes().hidden_size()};
  if (s1.mirror()) {
    const std::size_t recorded = train.size();
    train.reserve(2 * recorded);
    for (std::size_t k = 0; k < recorded; ++k) train.push_back(train::mirrored(train[k], geometry));
    out.notes.push_back(fmt::format("mirrored: {} training samples, half of them mirrored across the heading", train.size()));
  }
  if (s1.neighbours() > 0 && s1.neighbour_dropout() > 0.0) {
    std::mt19937_64 rng(config.schedule().seed() ^ 0x6e65696768626f75ULL);
    std::bernoulli_distribution drop(s1.neighbour_dropout());
    std::size_t dropped = 0;
    for (auto& sample : train) {
      if (!drop(rng)) continue;
      sample = train::without_neighbours(sample, geometry);
      ++dropped;
    }
    out.notes.push_back(fmt::format("neighbour dropout: {} of {} training samples without their neighbours", dropped, train.size()));
  }
  inference::Stream1Model model(geometry, network, config.schedule().seed(), s1.lanes().map_based());
  model.set_normalization(train::fit_normalization(train, model.geometry()));
  out.task = std::make_unique<train::Stream1Task>(std::move(model), std::move(train),
                                                  train::make_stream1_samples(validation_windows, geometry, lanes_of), r,
                                                  train::ModeTraining{s1.mode_loss_weight(), s1.anchored_first_mode(), s1.anchor_margin(),
                                                                      s1.calibrate_sigma(), selection_error(s1.select_best_by())});
  out.label = "stream 1";
  out.validation_loss_name = "nll";
  return out;
}

}  // namespace roadcast::train

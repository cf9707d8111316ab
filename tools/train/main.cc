// roadcast-train: trains stream 1 (the LSTM trajectory encoder-decoder, optionally regularized by
// stream 2's spectral clusters), stream 2 (the per-agent spectral encoder-decoder) or the behavior
// classifier on a dataset's training split or on the synthetic generator, with a progress bar, resumable
// checkpoints, the model of the lowest validation score written as a model file, and the curves
// that led to it as SVG.
#include <filesystem>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <google/protobuf/text_format.h>
#include <spdlog/spdlog.h>

#include "common/dataset_options.h"
#include "data/dataset_selection.h"
#include "nn/model_file.h"
#include "runtime/config_check.h"
#include "runtime/program_setup.h"
#include "runtime/resident_heap.h"
#include "runtime/text_proto.h"
#include "train/out_of_fold_calibration.h"
#include "train/stream1_sample_export.h"
#include "train/stream1_task.h"
#include "train/trainer.h"
#include "train/training_curves.h"
#include "train/training_setup.h"
#include "train_config.pb.h"
#include "util/progress_bar.h"
#include "util/text_file.h"

namespace roadcast {
namespace {

// " ade_m 0.93 fde_m 2.01 ...", or nothing without errors.
std::string format_errors(const train::ValidationScore& score) {
  std::string out;
  for (const auto& [name, value] : score.errors) out += fmt::format(" {} {:.3f}", name, value);
  return out;
}

int run(int argc, char** argv) {
  CLI::App app{
      "Trains stream 1 (LSTM encoder over agent-centric positions, K trajectory modes with probabilities, each a "
      "bivariate Gaussian per future step, anchored winner takes all, optionally with the spectral-cluster regularizer) or stream 2 (LSTM "
      "encoder-decoder over each agent's spectral "
      "coordinates) on the training split of a dataset, or on the synthetic generator by default; or the behavior "
      "classifier (a perceptron from each agent's driving against the traffic around it to its style) on synthetic scenes, "
      "free flow and dense. Writes the model of the lowest validation score (stream1.select_best_by: the NLL or an error "
      "in metres; stream 2: its MSE; behavior: 1 - weighted accuracy); checkpoints "
      "periodically; --resume continues from the checkpoint."};
  std::string config_path, out_path = "stream1.rcmodel", checkpoint_path, model_id, curves_dir, export_folder, log_level = "info";
  tools::DatasetOptions dataset_options;
  std::optional<int> steps, stream;
  std::optional<double> time_budget_s;
  bool resume = false;
  app.add_option("--config", config_path, "TrainConfig in protobuf text format (proto/train_config.proto)")->check(CLI::ExistingFile);
  dataset_options.add_to(app);
  app.add_option("--stream", stream,
                 "1: stream 1 (trajectories), 2: stream 2 (spectra), 3: the behavior classifier (synthetic only); overrides the config")
      ->check(CLI::IsMember({1, 2, 3}));
  app.add_option("--steps", steps, "Optimizer steps (overrides the config)")->check(CLI::PositiveNumber);
  app.add_option("--time-budget", time_budget_s, "Stop after this many seconds of training; 0 = no budget")->check(CLI::NonNegativeNumber);
  app.add_option("--out", out_path, "Model file to write");
  app.add_option("--checkpoint", checkpoint_path, "Checkpoint file (default: the model file + .checkpoint)");
  app.add_flag("--resume", resume, "Continue from the checkpoint");
  app.add_option("--curves", curves_dir,
                 "Write SVG curves into this folder: loss.svg (training and validation loss against the step) and, for "
                 "stream 1, errors.svg (validation ADE, FDE and minFDE in metres); the kept model's step marked");
  app.add_option("--export-samples", export_folder,
                 "Stream 1 only: write the training and validation samples as .npy arrays and the untrained model (its "
                 "normalization fitted) into this folder, and train nothing; for another trainer of the same network "
                 "(tools/train/stream1_yardstick.py)");
  app.add_option("--model-id", model_id, "Id stored in the model and named on every forecast (default: the file's stem)");
  runtime::add_log_level_option(app, log_level);
  CLI11_PARSE(app, argc, argv);
  runtime::setup_logging("train", log_level);
  if (checkpoint_path.empty()) checkpoint_path = out_path + ".checkpoint";
  if (model_id.empty()) model_id = std::filesystem::path(out_path).stem().string();

  return runtime::exit_code_of([&] {
    spdlog::debug("{}", runtime::keep_heap_resident().describe());  // as the benchmarks of its step run
    config::TrainConfig config;
    if (!config_path.empty()) runtime::load_text_proto(config_path, config);
    config::DatasetSelection& data_config = *config.mutable_data();
    dataset_options.apply(data_config);
    config::TrainingSchedule& schedule = *config.mutable_schedule();
    if (steps) schedule.set_steps(*steps);
    if (time_budget_s) schedule.set_time_budget_s(*time_budget_s);
    if (stream)
      config.set_stream(*stream == 3   ? config::TrainConfig::BEHAVIOR
                        : *stream == 2 ? config::TrainConfig::STREAM2
                                       : config::TrainConfig::STREAM1);
    runtime::check_config(config, config_path.empty() ? "defaults with flags" : config_path + " with flags");
    // A lanes map is taken from the config file's folder, as every config's map is (proto/map_config.proto).
    config::MapConfig& lanes_map = *config.mutable_stream1()->mutable_lanes()->mutable_map();
    if (!config_path.empty() && !lanes_map.path().empty()) {
      lanes_map.set_path((std::filesystem::path(config_path).parent_path() / lanes_map.path()).lexically_normal().string());
    }
    const config::Stream1LanesConfig& lanes = config.stream1().lanes();
    if (lanes.synthetic_road_map() && (!lanes_map.path().empty() || data_config.path_size() > 0)) {
      throw std::runtime_error("stream1.lanes.synthetic_road_map: for the synthetic generator (no data.path), and no lanes.map beside it");
    }
    if (lanes.paths() > 0 && lanes_map.path().empty() && !lanes.synthetic_road_map()) {
      throw std::runtime_error("stream1.lanes: paths, and neither a map nor synthetic_road_map");
    }

    spdlog::info("reading {}", data_config.path().empty() ? "the synthetic generator" : data_config.path(0));
    const data::SelectedScenes scenes = data::select_scenes(data_config);
    if (scenes.read.error_count > 0) spdlog::warn("{} malformed or refused lines skipped", scenes.read.error_count);
    train::PreparedTraining prepared = train::prepare_training(config, scenes);
    for (const std::string& note : prepared.notes) spdlog::info("{}", note);
    if (!export_folder.empty()) {
      const auto* task = dynamic_cast<const train::Stream1Task*>(prepared.task.get());
      if (task == nullptr) throw std::runtime_error("--export-samples: stream 1 only");
      model::ModelFile untrained = prepared.task->to_file();
      untrained.set_model_id(model_id);
      google::protobuf::TextFormat::PrintToString(config, untrained.mutable_training_config());
      untrained.set_dataset(scenes.dataset);
      untrained.set_split(scenes.split_rule);
      const auto n = train::export_stream1_samples(task->train_samples(), task->validation_samples(), task->model().geometry(), untrained,
                                                   export_folder);
      spdlog::info("wrote {} training and {} validation samples and the untrained model into {}", n.train, n.validation, export_folder);
      return 0;
    }
    train::Trainer trainer(schedule, *prepared.task);
    if (resume) {
      if (!std::filesystem::exists(checkpoint_path)) throw std::runtime_error(checkpoint_path + ": no checkpoint to resume");
      const model::ModelFile checkpoint = nn::read_model_file(checkpoint_path);
      trainer.resume(checkpoint);
      spdlog::info("resumed from {} at step {}", checkpoint_path, checkpoint.training_state().step());
    }

    util::ProgressBar bar("training " + prepared.label);
    const std::string loss_name = prepared.validation_loss_name;
    const auto result = trainer.train(
        [&](const train::TrainingProgress& p) {
          bar.update(
              p.step, p.steps,
              fmt::format("step {}/{} {} {:.4f} val {} {:.4f}{} {}", p.step, p.steps, p.warm_up ? "warm-up" : loss_name, p.loss, loss_name,
                          p.validation.loss, format_errors(p.validation), util::ProgressBar::format_duration(p.elapsed_s)),
              p.eta_s);
        },
        [&](const model::ModelFile& checkpoint) { nn::write_model_file(checkpoint_path, checkpoint); });
    bar.finish();
    if (result.stopped_by_time_budget) spdlog::warn("time budget reached after {} steps of {}", result.steps_done, schedule.steps());

    model::ModelFile file = result.best;
    std::unique_ptr<util::ProgressBar> fold_bar;
    int bar_fold = -1;
    const auto notes = train::calibrate(config, scenes, *prepared.task, file, [&](int fold, int folds, const train::TrainingProgress& p) {
      if (fold != bar_fold) {
        if (fold_bar) fold_bar->finish();
        fold_bar = std::make_unique<util::ProgressBar>(fmt::format("calibration fold {}/{}", fold + 1, folds));
        bar_fold = fold;
      }
      fold_bar->update(p.step, p.steps, fmt::format("step {}/{} {}", p.step, p.steps, util::ProgressBar::format_duration(p.elapsed_s)),
                       p.eta_s);
    });
    if (fold_bar) fold_bar->finish();
    for (const std::string& note : notes) spdlog::info("{}", note);
    file.set_model_id(model_id);
    google::protobuf::TextFormat::PrintToString(config, file.mutable_training_config());
    file.set_dataset(scenes.dataset);
    file.set_split(scenes.split_rule);
    auto add_metric = [&](const std::string& name, const std::string& split, double value) {
      model::Metric* m = file.add_metrics();
      m->set_name(name);
      m->set_split(split);
      m->set_value(value);
    };
    add_metric(loss_name, "validation", result.best_validation.loss);
    for (const auto& [name, value] : result.best_validation.errors) add_metric(name, "validation", value);
    for (const auto& [name, value] : prepared.validation_metrics) add_metric(name, "validation", value);
    add_metric("training_steps", "train", result.steps_done);
    add_metric("training_sequences_per_s", "train", result.samples_per_s);
    nn::write_model_file(out_path, file);
    spdlog::info("wrote {} ({}): {} steps in {}, {:.0f} sequences/s, kept step {} by {}: validation {} {:.4f}{}", out_path, model_id,
                 result.steps_done, util::ProgressBar::format_duration(result.elapsed_s), result.samples_per_s, result.best_step,
                 prepared.task->selected_by().empty() ? loss_name : prepared.task->selected_by(), loss_name, result.best_validation.loss,
                 format_errors(result.best_validation));
    if (!curves_dir.empty()) {
      std::filesystem::create_directories(curves_dir);
      util::write_text_file(curves_dir + "/loss.svg", train::loss_curve_plot(result.curve, loss_name, result.best_step));
      const std::string errors = train::error_curve_plot(result.curve, result.best_step);
      if (!errors.empty()) util::write_text_file(curves_dir + "/errors.svg", errors);
      spdlog::info("wrote the training curves into {}", curves_dir);
    }
    return 0;
  });
}

}  // namespace
}  // namespace roadcast

int main(int argc, char** argv) { return roadcast::run(argc, argv); }

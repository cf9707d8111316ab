// roadcast-train: trains stream 1 (the LSTM trajectory encoder-decoder) on a dataset's training
// split or on the synthetic generator, with a progress bar, resumable checkpoints and the model of
// lowest validation loss written as a model file for roadcast-eval and roadcast-trajectory.
#include <filesystem>
#include <iostream>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <google/protobuf/text_format.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "core/progress_bar.h"
#include "core/text_proto.h"
#include "common/dataset_options.h"
#include "data/dataset_selection.h"
#include "eval/constant_velocity_fit.h"
#include "eval/trajectory_evaluation.h"
#include "learned/stream1_trainer.h"
#include "nn/model_file.h"
#include "train_config.pb.h"

namespace roadcast {
namespace {

int run(int argc, char** argv) {
  CLI::App app{
      "Trains stream 1 (LSTM encoder-decoder over agent-centric positions, bivariate Gaussian per future step) "
      "on the training split of a dataset, or on the synthetic generator by default. Writes the model of lowest "
      "validation NLL; checkpoints periodically; --resume continues from the checkpoint."};
  std::string config_path, out_path = "stream1.rcmodel", checkpoint_path, model_id, log_level = "info";
  tools::DatasetOptions dataset_options;
  std::optional<int> steps;
  std::optional<double> time_budget_s;
  bool resume = false;
  app.add_option("--config", config_path, "TrainConfig in protobuf text format (idl/train_config.proto)")->check(CLI::ExistingFile);
  dataset_options.add_to(app);
  app.add_option("--steps", steps, "Optimizer steps (overrides the config)")->check(CLI::PositiveNumber);
  app.add_option("--time-budget", time_budget_s, "Stop after this many seconds of training; 0 = no budget")->check(CLI::NonNegativeNumber);
  app.add_option("--out", out_path, "Model file to write");
  app.add_option("--checkpoint", checkpoint_path, "Checkpoint file (default: the model file + .checkpoint)");
  app.add_flag("--resume", resume, "Continue from the checkpoint");
  app.add_option("--model-id", model_id, "Id stored in the model and named on every forecast (default: the file's stem)");
  app.add_option("--log-level", log_level, "trace, debug, info, warn, error, critical or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}));
  CLI11_PARSE(app, argc, argv);
  spdlog::set_default_logger(spdlog::stderr_color_mt("train"));
  spdlog::set_level(spdlog::level::from_str(log_level));
  if (checkpoint_path.empty()) checkpoint_path = out_path + ".checkpoint";
  if (model_id.empty()) model_id = std::filesystem::path(out_path).stem().string();

  try {
    config::TrainConfig config;
    if (!config_path.empty()) core::load_text_proto(config_path, config);
    config::DatasetSelection& data_config = *config.mutable_data();
    dataset_options.apply(data_config);
    config::Stream1TrainConfig& s1 = *config.mutable_stream1();
    if (steps) s1.set_steps(*steps);
    if (time_budget_s) s1.set_time_budget_s(*time_budget_s);

    spdlog::info("reading {}", data_config.path().empty() ? "the synthetic generator" : data_config.path(0));
    const data::SelectedScenes scenes = data::select_scenes(data_config);
    if (scenes.read.error_count > 0) spdlog::warn("{} malformed or refused lines skipped", scenes.read.error_count);
    const double step_s = scenes.step_s();
    const std::int64_t step_ns = std::llround(step_s * 1e9);
    const data::WindowOptions windows{data_config.observed_steps(), data_config.predicted_steps(), data_config.window_stride()};
    const auto train_windows = eval::windows_of(scenes.train, windows);
    const auto validation_windows = eval::spread_sample(eval::windows_of(scenes.validation, windows),
                                                        static_cast<std::size_t>(s1.validation_windows()));
    spdlog::info("{}: {} training scenes ({} windows), {} validation scenes ({} windows used), {} irregular left out; step {} s",
                 scenes.dataset, scenes.train.size(), train_windows.size(), scenes.validation.size(), validation_windows.size(),
                 scenes.irregular_train, step_s);
    if (train_windows.empty()) throw std::runtime_error("no training windows: the tracks are shorter than observed + predicted steps");

    learned::Stream1Geometry geometry{data_config.observed_steps(), data_config.predicted_steps(), step_s,
                                      s1.heading_steps(),            s1.velocity_steps(),
                                      s1.residual_over_constant_velocity()};
    if (geometry.velocity_steps == 0) {
      const auto fit = eval::fit_constant_velocity(eval::spread_sample(train_windows, 20000), step_ns, 10);
      geometry.velocity_steps = fit.best.velocity_steps;
      spdlog::info("constant-velocity reference: k = {} (lowest training ADE, {:.3f} m)", geometry.velocity_steps,
                   fit.train_ade_m[static_cast<std::size_t>(geometry.velocity_steps - 1)]);
    }
    auto train_samples = learned::make_stream1_samples(train_windows, geometry);
    learned::Stream1Model model(geometry, s1.hidden_size(), s1.seed());
    model.fit_normalization(train_samples);
    learned::Stream1Trainer trainer(s1, std::move(model), std::move(train_samples),
                                    learned::make_stream1_samples(validation_windows, geometry));
    if (resume) {
      if (!std::filesystem::exists(checkpoint_path)) throw std::runtime_error(checkpoint_path + ": no checkpoint to resume");
      const model::ModelFile checkpoint = nn::read_model_file(checkpoint_path);
      trainer.resume(checkpoint);
      spdlog::info("resumed from {} at step {}", checkpoint_path, checkpoint.training_state().step());
    }

    core::ProgressBar bar("training stream 1");
    const auto result = trainer.train(
        [&](const learned::TrainingProgress& p) {
          bar.update(p.step, p.steps,
                     fmt::format("step {}/{} {} {:.3f} val nll {:.3f} {}", p.step, p.steps, p.nll ? "nll" : "mse", p.loss,
                                 p.validation_nll, core::ProgressBar::format_duration(p.elapsed_s)),
                     p.eta_s);
        },
        [&](const model::ModelFile& checkpoint) { nn::write_model_file(checkpoint_path, checkpoint); });
    bar.finish();
    if (result.stopped_by_time_budget) spdlog::warn("time budget reached after {} steps of {}", result.steps_done, s1.steps());

    model::ModelFile file = result.best;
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
    add_metric("nll", "validation", result.best_validation_nll);
    add_metric("training_steps", "train", result.steps_done);
    add_metric("training_sequences_per_s", "train", result.samples_per_s);
    nn::write_model_file(out_path, file);
    spdlog::info("wrote {} ({}): {} steps in {}, {:.0f} sequences/s, best validation NLL {:.3f}", out_path, model_id,
                 result.steps_done, core::ProgressBar::format_duration(result.elapsed_s), result.samples_per_s,
                 result.best_validation_nll);
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}

}  // namespace
}  // namespace roadcast

int main(int argc, char** argv) { return roadcast::run(argc, argv); }

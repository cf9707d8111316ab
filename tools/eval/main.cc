// roadcast-eval: scores trajectory forecasts on the test split, in metres against the recorded
// future: constant velocity from the last two positions, constant velocity averaged over k steps
// (k and both baselines' sigmas fitted on the training split), the map-based method on a map (or
// each place's map) given, and each stream 1 model given, all on the same windows in the same run;
// vehicles apart from pedestrians and cyclists, pooled and by place (eval/window_groups.h).
// Markdown on stdout; JSON, Markdown and SVG files on request.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "common/dataset_options.h"
#include "core/stamp.h"
#include "data/dataset_selection.h"
#include "eval/behavior_evaluation.h"
#include "eval/constant_velocity_fit.h"
#include "eval/eval_markdown.h"
#include "eval/eval_plots.h"
#include "eval/grouped_evaluation.h"
#include "eval/trajectory_evaluation.h"
#include "eval_config.pb.h"
#include "inference/stream1_predictor.h"
#include "inference/trajectory_predictor_factory.h"
#include "nn/model_file.h"
#include "runtime/config_check.h"
#include "runtime/program_setup.h"
#include "runtime/text_proto.h"
#include "util/json_report.h"
#include "util/progress_bar.h"
#include "util/text_file.h"

namespace roadcast {
namespace {

void write_file(const std::string& path, const std::string& text) {
  util::write_text_file(path, text);
  spdlog::info("wrote {}", path);
}

// The map-based method: with map.path a file, that map everywhere; with a folder, each place's
// map `<folder>/<place>.osm` (INTERACTION's maps/ folder), every place of the test scenes needing one.
eval::ScoredMethod map_based_method(const config::EvalConfig& config, const std::string& config_dir,
                                    const std::vector<const std::vector<core::Scene>*>& test_sides) {
  eval::ScoredMethod m{"baseline", nullptr, {}, true};
  const lanes::MapBasedParameters parameters = inference::map_based_parameters(config.map_based());
  const std::filesystem::path folder = std::filesystem::path(config_dir) / config.map().path();
  if (!std::filesystem::is_directory(folder)) {
    m.everywhere = std::make_unique<lanes::MapBasedPredictor>(inference::load_map_lanes(config.map(), config_dir), parameters);
    return m;
  }
  for (const auto* side : test_sides) {
    for (const core::Scene& s : *side) {
      if (s.place.empty()) throw std::runtime_error(fmt::format("{}: a folder of maps, but {} names no place", folder.string(), s.name));
      if (m.at_place.count(s.place) > 0) continue;
      config::MapConfig place_map = config.map();
      place_map.set_path((folder / (s.place + ".osm")).string());
      if (!std::filesystem::exists(place_map.path())) {
        throw std::runtime_error(fmt::format("{}: no map of place {} ({})", place_map.path(), s.place, s.name));
      }
      spdlog::info("map of {}: {}", s.place, place_map.path());
      m.at_place[s.place] = std::make_unique<lanes::MapBasedPredictor>(inference::load_map_lanes(place_map, "."), parameters);
    }
  }
  return m;
}

int run(int argc, char** argv) {
  CLI::App app{
      "Evaluates trajectory forecasts on the test split of a dataset (the synthetic generator by default): of the most "
      "likely mode ADE, FDE, RMSE and 2-sigma coverage per horizon step and miss rate; minADE_K, minFDE_K, miss rate "
      "and Brier-minFDE over the K most likely modes; the mixture's NLL; in metres against the recorded future, for "
      "the constant-velocity baselines and every --model, on the same windows."};
  std::string config_path, json_path, markdown_path, plots_dir, map_path, log_level = "info";
  std::vector<std::string> model_paths;
  std::string behavior_model_path;
  tools::DatasetOptions dataset_options;
  app.add_option("--config", config_path, "EvalConfig in protobuf text format (proto/eval_config.proto)")->check(CLI::ExistingFile);
  dataset_options.add_to(app);
  app.add_option("--model", model_paths, "Stream 1 model files (roadcast-train) to evaluate beside the baselines")
      ->check(CLI::ExistingFile);
  app.add_option("--map", map_path,
                 "A lanelet2 map of the recordings' place, or a folder of maps named after the places (<place>.osm, as "
                 "INTERACTION's maps/ for its location folders); overrides the config's map.path. Projector from the config, "
                 "UTM at 0, 0 by default, as INTERACTION's maps. The map-based method is scored beside the baselines")
      ->check(CLI::ExistingPath);
  app.add_option("--behavior-model", behavior_model_path,
                 "Behavior classifier model file (roadcast-train --stream 3) to score beside the rule and the speed baseline")
      ->check(CLI::ExistingFile);
  app.add_option("--json", json_path, "Write the report as JSON here");
  app.add_option("--markdown", markdown_path, "Write the report as Markdown here");
  app.add_option("--plots", plots_dir,
                 "Write SVG plots into this folder: rmse.svg (RMSE against horizon per method), theta.svg (theta' per agent "
                 "coloured by label) and forecasts.svg (forecasts with 2-sigma ellipses over a test scene)");
  runtime::add_log_level_option(app, log_level);
  CLI11_PARSE(app, argc, argv);
  runtime::setup_logging("eval", log_level);

  return runtime::exit_code_of([&] {
    config::EvalConfig config;
    if (!config_path.empty()) runtime::load_text_proto(config_path, config);
    config::DatasetSelection& data_config = *config.mutable_data();
    dataset_options.apply(data_config);
    if (!map_path.empty()) config.mutable_map()->set_path(map_path);
    runtime::check_config(config, config_path.empty() ? "defaults with flags" : config_path + " with flags");

    const data::SelectedScenes scenes = data::select_scenes(data_config);
    if (scenes.read.error_count > 0) spdlog::warn("{} malformed or refused lines skipped", scenes.read.error_count);
    const double step_s = scenes.step_s();
    const std::int64_t step_ns = core::seconds_to_ns(step_s);
    data::WindowOptions options{data_config.observed_steps(), data_config.predicted_steps(), data_config.window_stride()};
    const auto calibration =
        eval::spread_sample(eval::windows_of(scenes.train, options), static_cast<std::size_t>(config.max_calibration_windows()));
    if (calibration.empty()) throw std::runtime_error("no training windows to fit the baselines on");
    const eval::ConstantVelocityFit fit = eval::fit_constant_velocity(calibration, step_ns, config.max_velocity_steps());
    const auto last_two = eval::fit_constant_velocity_sigma(calibration, step_ns, 1);

    report::EvalReport report;
    report.set_dataset(scenes.dataset);
    report.set_step_s(step_s);
    report.set_observed_steps(static_cast<std::uint32_t>(options.observed));
    report.set_predicted_steps(static_cast<std::uint32_t>(options.predicted));
    report.set_split_rule(scenes.split_rule);
    report.set_miss_threshold_m(config.miss_threshold_m());
    std::vector<int> top_k(config.top_k().begin(), config.top_k().end());
    if (top_k.empty()) top_k = {1, 6};
    std::string ades;
    for (double a : fit.train_ade_m) ades += fmt::format("{}{:.3f}", ades.empty() ? "" : " ", a);
    report.set_baseline_choice(
        fmt::format("Averaged-velocity baseline: k = {} of 1..{} by training ADE ({} m); sigma(t) = s0 + g t fitted on {} training "
                    "windows (k = {}: {:.2f} + {:.2f} t m; k = 1: {:.2f} + {:.2f} t m).",
                    fit.best.velocity_steps, fit.train_ade_m.size(), ades, calibration.size(), fit.best.velocity_steps, fit.best.sigma0_m,
                    fit.best.sigma_growth_mps, last_two.sigma0_m, last_two.sigma_growth_mps));

    std::vector<eval::ScoredMethod> methods;
    methods.push_back({"baseline", std::make_unique<forecast::ConstantVelocityPredictor>(last_two), {}, false});
    if (fit.best.velocity_steps != 1)
      methods.push_back({"baseline", std::make_unique<forecast::ConstantVelocityPredictor>(fit.best), {}, false});
    const std::size_t baseline_to_beat = methods.size() - 1;  // the averaged-velocity one when k > 1
    if (!config.map().path().empty()) {
      const std::string config_dir = config_path.empty() ? "." : std::filesystem::path(config_path).parent_path().string();
      methods.push_back(map_based_method(config, config_dir.empty() ? "." : config_dir, {&scenes.test, &scenes.irregular_test}));
    }
    for (const std::string& path : model_paths) {
      const model::ModelFile file = nn::read_model_file(path);
      inference::Stream1Model model = inference::Stream1Model::from_file(file);
      if (core::seconds_to_ns(model.geometry().step_s) != step_ns) {
        throw std::runtime_error(
            fmt::format("{}: the model forecasts steps of {} s, the data has {} s", path, model.geometry().step_s, step_s));
      }
      methods.push_back({"learned", std::make_unique<inference::Stream1Predictor>(std::move(model), file.model_id()), {}, false});
      // The test windows hold the neighbours that any model reads.
      const forecast::NeighbourReach reach = methods.back().everywhere->neighbour_reach();
      options.neighbour_radius_m = std::max(options.neighbour_radius_m, reach.radius_m);
      options.max_neighbours = std::max(options.max_neighbours, reach.count);
    }

    const std::vector<std::pair<std::string, const std::vector<core::Scene>*>> splits = {{"test", &scenes.test},
                                                                                         {"test-irregular", &scenes.irregular_test}};
    std::vector<std::pair<std::string, std::vector<eval::WindowGroup>>> grouped;
    std::size_t total = 0, done = 0;
    for (const auto& [name, split_scenes] : splits) {
      grouped.emplace_back(name, eval::window_groups(*split_scenes, options));
      total += grouped.back().second.size() * methods.size();
    }
    util::ProgressBar bar("evaluating");
    for (const auto& [name, groups] : grouped) {
      eval::score_groups(name, groups, methods, step_ns, config.miss_threshold_m(), top_k, report,
                         [&](const std::string& what) { bar.update(static_cast<double>(++done), static_cast<double>(total), what, NAN); });
    }
    bar.finish();

    std::optional<inference::BehaviorClassifierModel> classifier;
    std::string classifier_id;
    if (!behavior_model_path.empty()) {
      const model::ModelFile file = nn::read_model_file(behavior_model_path);
      classifier = inference::BehaviorClassifierModel::from_file(file);
      classifier_id = file.model_id();
      if (classifier->observed_steps() != options.observed || core::seconds_to_ns(classifier->step_s()) != step_ns) {
        throw std::runtime_error(fmt::format("{}: the classifier observes {} steps of {} s, the windows {} of {} s", behavior_model_path,
                                             classifier->observed_steps(), classifier->step_s(), options.observed, step_s));
      }
    }
    spdlog::info("behavior: running the graph stage over the training and test scenes");
    const auto test_windows = eval::windows_of(scenes.test, options);
    *report.mutable_behavior() = eval::evaluate_behavior(
        eval::behavior_windows(
            scenes.train,
            eval::spread_sample(eval::windows_of(scenes.train, options), static_cast<std::size_t>(config.max_calibration_windows())),
            scenes, config.graph_stage()),
        eval::behavior_windows(scenes.test, test_windows, scenes, config.graph_stage()), classifier ? &*classifier : nullptr,
        classifier_id);

    const std::string markdown = eval::format_eval_markdown(report);
    std::cout << markdown;
    if (!markdown_path.empty()) write_file(markdown_path, markdown);
    if (!json_path.empty()) write_file(json_path, util::to_json(report));
    if (!plots_dir.empty()) {
      std::filesystem::create_directories(plots_dir);
      write_file(plots_dir + "/rmse.svg", eval::rmse_plot(report));
      write_file(plots_dir + "/theta.svg", eval::theta_plot(scenes.test.front(), scenes, config.graph_stage(), report.behavior()));
      std::vector<forecast::TrajectoryPredictor*> drawn = {methods[baseline_to_beat].everywhere.get()};
      for (const eval::ScoredMethod& m : methods) {
        if (m.kind == "learned") drawn.push_back(m.everywhere.get());
      }
      write_file(plots_dir + "/forecasts.svg", eval::forecast_plot(scenes.test.front(), options, drawn));
    }
    return 0;
  });
}

}  // namespace
}  // namespace roadcast

int main(int argc, char** argv) { return roadcast::run(argc, argv); }

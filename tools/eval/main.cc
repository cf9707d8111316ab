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
#include <map>
#include <optional>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "common/dataset_options.h"
#include "core/stamp.h"
#include "data/dataset_selection.h"
#include "data/split_overlap.h"
#include "eval/behavior_evaluation.h"
#include "eval/constant_velocity_fit.h"
#include "eval/eval_markdown.h"
#include "eval/eval_plots.h"
#include "eval/grouped_evaluation.h"
#include "eval/spread_fit.h"
#include "eval/trajectory_evaluation.h"
#include "eval_config.pb.h"
#include "inference/place_maps.h"
#include "inference/stream1_predictor.h"
#include "inference/trajectory_predictor_factory.h"
#include "nn/model_file.h"
#include "runtime/config_check.h"
#include "runtime/program_setup.h"
#include "runtime/text_proto.h"
#include "train_config.pb.h"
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
// map `<folder>/<place>.osm` (INTERACTION's maps/ folder). Every place of the test recordings needs
// its map; training places without one are left out of the fit. Its spread is fitted on the
// training recordings' vehicles (eval/spread_fit.h), as the constant-velocity baselines' is, and
// `note` says how.
eval::ScoredMethod map_based_method(const config::EvalConfig& config, const inference::PlaceMaps& maps, const data::SelectedScenes& scenes,
                                    const data::WindowOptions& options, std::int64_t step_ns, std::string& note) {
  const auto method_with = [&](const lanes::MapBasedParameters& parameters) {
    eval::ScoredMethod m{"baseline", nullptr, {}, true};
    for (const auto& [place, lanes] : maps.all()) {
      auto predictor = std::make_unique<lanes::MapBasedPredictor>(lanes, parameters);
      if (maps.one_map()) {
        m.everywhere = std::move(predictor);
      } else {
        m.at_place[place] = std::move(predictor);
      }
    }
    return m;
  };

  lanes::MapBasedParameters parameters = inference::map_based_parameters(config.map_based());
  const eval::ScoredMethod configured = method_with(parameters);
  std::vector<eval::WindowGroup> train = eval::window_groups(scenes.train, options);
  std::erase_if(train, [&](const eval::WindowGroup& g) { return configured.for_group(g) == nullptr; });
  std::size_t vehicle_windows = 0;
  for (const eval::WindowGroup& g : train) vehicle_windows += g.windows.size();
  if (vehicle_windows == 0) {
    note = " Map-based spread: as configured (no training vehicles at a place with a map).";
    return method_with(parameters);
  }
  // Each place's share of the fit is its share of the training vehicles.
  const auto at_most = static_cast<std::size_t>(config.max_calibration_windows());
  std::size_t fitted_on = 0;
  std::vector<const eval::WindowGroup*> samples;
  for (eval::WindowGroup& g : train) {
    const std::size_t share = at_most == 0 ? 0 : std::max<std::size_t>(1, at_most * g.windows.size() / vehicle_windows);
    g.windows = eval::spread_sample(g.windows, share);
    fitted_on += g.windows.size();
    samples.push_back(&g);
  }
  const std::optional<eval::TrajectoryScorer> pooled = eval::pooled_score(configured, samples, step_ns, config.miss_threshold_m(), {1, 6});
  const report::MethodScore fit_score = pooled->score("map-based", "baseline");
  const eval::SpreadLine line =
      eval::fit_spread_line({fit_score.rmse_m().begin(), fit_score.rmse_m().end()}, static_cast<double>(step_ns) * 1e-9);
  note = fmt::format(
      " Map-based spread fitted on {} training windows of vehicles: {:.2f} + {:.2f} t m (serve it with map_based {{ sigma0_m: {:.2f} "
      "sigma_growth_mps: {:.2f} }}; configured {:.2f} + {:.2f} t).",
      fitted_on, line.sigma0_m, line.growth_mps, line.sigma0_m, line.growth_mps, parameters.sigma0_m, parameters.sigma_growth_mps);
  parameters.sigma0_m = line.sigma0_m;
  parameters.sigma_growth_mps = line.growth_mps;
  return method_with(parameters);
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

    // No model is scored on what it trained on (data/split_overlap.h), by the selection its file
    // carries: refused before the data is read.
    std::vector<model::ModelFile> model_files;
    for (const std::string& path : model_paths) {
      model_files.push_back(nn::read_model_file(path));
      config::TrainConfig trained;
      runtime::parse_text_proto(model_files.back().training_config(), path + ": its training config", trained);
      if (const auto why = data::trained_on_test_side(trained.data(), data_config)) throw std::runtime_error(path + ": " + *why);
    }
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
    std::optional<inference::PlaceMaps> maps;
    if (!config.map().path().empty()) {
      const std::string config_dir = config_path.empty() ? "." : std::filesystem::path(config_path).parent_path().string();
      maps.emplace(config.map(), config_dir.empty() ? "." : config_dir);
      maps->load_for(scenes.test, true);
      maps->load_for(scenes.irregular_test, true);
      maps->load_for(scenes.train, false);
      std::string note;
      methods.push_back(map_based_method(config, *maps, scenes, options, step_ns, note));
      report.set_baseline_choice(report.baseline_choice() + note);
    }
    for (std::size_t m = 0; m < model_paths.size(); ++m) {
      const std::string& path = model_paths[m];
      const model::ModelFile& file = model_files[m];
      inference::Stream1Model model = inference::Stream1Model::from_file(file);
      if (core::seconds_to_ns(model.geometry().step_s) != step_ns) {
        throw std::runtime_error(
            fmt::format("{}: the model forecasts steps of {} s, the data has {} s", path, model.geometry().step_s, step_s));
      }
      // The test windows hold the neighbours that any model reads.
      const forecast::NeighbourReach reach = inference::stream1_neighbour_reach(model.geometry());
      options.neighbour_radius_m = std::max(options.neighbour_radius_m, reach.radius_m);
      options.max_neighbours = std::max(options.max_neighbours, reach.count);
      if (model.reads_lanes() && maps) {
        // Its lanes from each place's map: one predictor a place.
        eval::ScoredMethod learned{"learned", nullptr, {}, false};
        for (const auto& [place, lanes] : maps->all()) {
          auto predictor = std::make_unique<inference::Stream1Predictor>(inference::Stream1Model::from_file(file), file.model_id(), lanes);
          if (maps->one_map()) {
            learned.everywhere = std::move(predictor);
          } else {
            learned.at_place[place] = std::move(predictor);
          }
        }
        methods.push_back(std::move(learned));
      } else {
        if (model.reads_lanes()) spdlog::warn("{} reads lanes, and no map is given: it sees none", path);
        methods.push_back({"learned", std::make_unique<inference::Stream1Predictor>(std::move(model), file.model_id()), {}, false});
      }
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

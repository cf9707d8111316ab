// roadcast-inspect: what a dataset (or the synthetic default) holds, what its traffic graphs look
// like, and how the behavior rule labels it.
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "data/dataset_reader.h"
#include "inspect/dataset_inspector.h"
#include "inspect/report_table.h"
#include "inspect_config.pb.h"
#include "runtime/config_check.h"
#include "runtime/program_setup.h"
#include "runtime/text_proto.h"
#include "util/json_report.h"

int main(int argc, char** argv) {
  using namespace roadcast;
  CLI::App app{
      "Inspects trajectory datasets (any supported format, a file or a folder) or the built-in synthetic "
      "traffic: frames, agents, classes, traffic-graph statistics and compute time, and behavior labels. "
      "For synthetic traffic it also reports the behavior rule's weighted accuracy against the true "
      "driver styles, for both theta' variants, with thresholds calibrated on a second scene."};
  std::vector<std::string> paths;
  bool synthetic = false;
  bool json = false;
  std::string format_name;
  std::string config_path;
  std::string log_level = "info";
  std::optional<int> agents;
  std::optional<std::uint64_t> seed;
  std::optional<double> duration_s;
  app.add_option("paths", paths, "Dataset files or folders (each folder is read recursively)");
  app.add_flag("--synthetic", synthetic, "Inspect the synthetic default scene (the default without paths)");
  app.add_option("--format", format_name, "Dataset format instead of detection")->check(CLI::IsMember(data::dataset_format_names()));
  app.add_option("--config", config_path, "InspectConfig in protobuf text format (proto/inspect_config.proto)")->check(CLI::ExistingFile);
  app.add_option("--agents", agents, "Synthetic: number of agents (overrides the config)")->check(CLI::Range(1, 100000));
  app.add_option("--seed", seed, "Synthetic: seed (overrides the config)");
  app.add_option("--duration", duration_s, "Synthetic: recorded seconds (overrides the config)")->check(CLI::PositiveNumber);
  app.add_flag("--json", json, "Print the report as JSON instead of a table");
  runtime::add_log_level_option(app, log_level);
  CLI11_PARSE(app, argc, argv);
  runtime::setup_logging("inspect", log_level);

  return runtime::exit_code_of([&] {
    config::InspectConfig config;
    if (!config_path.empty()) runtime::load_text_proto(config_path, config);
    if (agents) config.mutable_synthetic()->set_agents(*agents);
    if (seed) config.mutable_synthetic()->set_seed(*seed);
    if (duration_s) config.mutable_synthetic()->set_duration_s(*duration_s);
    runtime::check_config(config, config_path.empty() ? "defaults with flags" : config_path + " with flags");
    const std::optional<data::DatasetFormat> format = format_name.empty() ? std::nullopt : data::dataset_format_from_name(format_name);

    report::InspectReport report;
    if (synthetic || paths.empty()) {
      spdlog::info("generating the synthetic scene ({} agents, {} s) and its calibration twin", config.synthetic().agents(),
                   config.synthetic().duration_s());
      *report.add_datasets() = inspect::inspect_synthetic(config);
    }
    for (const std::string& path : paths) {
      spdlog::info("reading {}", path);
      core::ReadReport read;
      const std::vector<core::Scene> scenes = data::read_dataset(path, format, read);
      if (read.error_count > 0) spdlog::warn("{}: {} malformed or refused lines skipped", path, read.error_count);
      for (const auto& e : read.errors) spdlog::debug("{}", e);
      std::string detected = format ? std::string(data::dataset_format_name(*format)) : "";
      if (!format && !scenes.empty()) {
        const auto f = data::detect_format(scenes.front().name);
        detected = f ? std::string(data::dataset_format_name(*f)) : "unknown";
      }
      spdlog::info("{}: {} scenes; running the graph stage", path, scenes.size());
      *report.add_datasets() = inspect::inspect_scenes(path, detected, scenes, read, config);
    }
    if (json) {
      std::cout << util::to_json(report) << "\n";
    } else {
      std::cout << inspect::format_report_table(report);
    }
    return 0;
  });
}

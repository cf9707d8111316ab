// roadcast-loadtest: drives the four RoadCast services with roadcast-replay over a matrix of scenes
// and rates and reports, per output topic, end-to-end latency, throughput and losses, per service
// CPU, memory and compute time, the bare DDS hop beside them, the Google Benchmark compute figures
// and the targets, met or not: REPORT.md, report.json and latency.svg in --out.
#include <algorithm>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <memory>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <google/protobuf/util/json_util.h>
#include <spdlog/spdlog.h>

#include "dds/program_options.h"
#include "floor_probe.h"
#include "inference/trajectory_predictor_factory.h"
#include "load_case_runner.h"
#include "loadtest/benchmark_results.h"
#include "loadtest/load_targets.h"
#include "loadtest/loadtest_markdown.h"
#include "loadtest/process_usage.h"
#include "nn/model_file.h"
#include "runtime/build_target.h"
#include "runtime/config_check.h"
#include "runtime/installed_paths.h"
#include "runtime/program_setup.h"
#include "runtime/stop_signal.h"
#include "runtime/text_proto.h"
#include "security/identity_credentials.h"
#include "security/keystore.h"
#include "stalled_consumer.h"
#include "util/child_process.h"
#include "util/json_report.h"
#include "util/progress_bar.h"
#include "util/text_file.h"

namespace roadcast {
namespace {

namespace fs = std::filesystem;

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%d %H:%M:%S", std::gmtime(&t));
  return text;
}

// One Google Benchmark program's medians, or none (with a warning) when it cannot run.
std::vector<report::BenchmarkFigure> run_benchmark(const std::string& program, const std::string& filter, const std::string& log_dir) {
  if (!fs::exists(program)) {
    spdlog::warn("{} is not built: its figures are left out", program);
    return {};
  }
  const std::string out = log_dir + "/" + fs::path(program).filename().string() + ".json";
  util::ChildProcess p(
      program,
      {"--benchmark_filter=" + filter, "--benchmark_repetitions=3", "--benchmark_report_aggregates_only=true", "--benchmark_format=json"},
      out);
  if (p.wait(std::chrono::minutes(5)).value_or(-1) != 0) {
    spdlog::warn("{} failed or took over 5 minutes: its figures are left out", program);
    return {};
  }
  return loadtest::benchmark_medians(util::read_text_file(out));
}

// PyTorch's training figures (tools/train/pytorch_yardstick.py with Debian's python3-torch), or
// "" with a warning when it cannot run here.
std::string pytorch_figures(const std::string& log_dir) {
  const std::string script = runtime::data_file("train/pytorch_yardstick.py");
  const std::string out = log_dir + "/pytorch.json";
  fs::remove(out);
  spdlog::info("PyTorch's training speed on the same networks ({})", script);
  util::ChildProcess p("/usr/bin/python3", {script, "--json", out}, log_dir + "/pytorch.log", true);
  if (p.wait(std::chrono::minutes(10)).value_or(-1) != 0 || !fs::exists(out)) {
    spdlog::warn("the PyTorch yardstick did not run (is python3-torch installed? see {}/pytorch.log)", log_dir);
    return "";
  }
  return util::read_text_file(out);
}

// The served stream 1 model's floating-point operations per agent and frame: the encoder's W x
// and U h over the observed steps; the recurrent decoder's W once and U h per future step with its
// head per step, or the direct head's one product; the mode logits.
double stream1_mflop_per_agent() {
  const model::Architecture a = nn::read_model_file(inference::default_stream1_model_path()).architecture();
  const double gates = 4.0 * a.hidden_size(), outputs = 5.0 * a.modes();
  const double steps_in = std::floor((a.observed_steps() - 1.0) / std::max(a.steps_per_input(), 1u));
  const double encoder = steps_in * 2 * gates * (a.input_size() + a.hidden_size());
  const double decoder = a.decoder() == "direct" ? 0.0 : 2 * gates * a.hidden_size() * (1.0 + a.predicted_steps());
  const double head = a.predicted_steps() * 2.0 * outputs * a.hidden_size();
  const double logits = 2.0 * a.modes() * a.hidden_size();
  return (encoder + decoder + head + logits) * 1e-6;
}

void write_report(report::LoadTestReport& r, const std::string& out_dir) {
  r.clear_targets();
  for (const auto& t : loadtest::check_targets(r)) *r.add_targets() = t;
  util::write_text_file(out_dir + "/REPORT.md", loadtest::loadtest_markdown(r));
  util::write_text_file(out_dir + "/report.json", util::to_json(r));
  util::write_text_file(out_dir + "/latency.svg", loadtest::latency_plot(r, loadtest::kSceneRateHz));
  spdlog::info("wrote {0}/REPORT.md, {0}/report.json, {0}/latency.svg", out_dir);
  for (const auto& t : r.targets()) {
    spdlog::info("{}: {} -> {}", t.target(), t.measured(), !t.measured_in_run() ? "not run" : t.met() ? "met" : "NOT met");
  }
}

// A keystore for the secured cases alone, made anew in `dir`, valid for two days.
std::string throwaway_keystore(const std::string& dir) {
  fs::remove_all(dir);
  security::KeystoreOptions options;
  options.validity_days = 2;
  security::create_keystore(dir, options);
  spdlog::info("secured cases: a throwaway keystore in {}", dir);
  return dir;
}

int run(int argc, char** argv) {
  CLI::App app{
      "roadcast-loadtest: starts the four RoadCast services (or uses running ones), replays synthetic scenes of "
      "50 to 1000 agents and the Lyft scene at 10 Hz, 20 Hz, 200 Hz (Lyft) and flat out, with one and two trajectory workers, and reports "
      "end-to-end latency, throughput, "
      "losses, CPU and memory per service, the bare DDS hop and the compute benchmarks against the targets."};
  dds::CommonOptions common;
  common.domain = 77;
  // The services, the replay and the benchmarks are this program's siblings (build/bin, or the installed bin/).
  const std::string siblings = runtime::program_dir().string();
  std::string config_path, out_dir = "build/loadtest", lyft_path, bench_dir = siblings;
  std::string service_dir = siblings, replay_path = siblings + "/roadcast-replay";
  bool use_running = false, no_benchmarks = false;
  std::string from_json;
  dds::add_common_options(app, common, "roadcast-loadtest");
  app.get_option("--keystore")
      ->description(
          "The keystore of the secured cases (the config's secured_agent_counts and secured_lyft_rates_hz; default: "
          "$ROADCAST_KEYSTORE, else a throwaway one made in the logs folder). The other cases run unsecured");
  app.add_option("--config", config_path,
                 "LoadTestConfig (proto/loadtest_config.proto) in protobuf text format; absent fields keep their defaults")
      ->check(CLI::ExistingFile);
  app.add_option(
      "--out", out_dir,
      "Folder for REPORT.md, report.json, latency.svg, the processes' logs and each case's frame timeline (logs/caseNN-frames.csv)");
  app.add_option("--lyft", lyft_path, "The Lyft scene folder or file (default: the config's lyft_path)");
  app.add_flag("--use-running", use_running, "Drive services already running on --domain instead of starting them");
  app.add_option("--service-dir", service_dir,
                 "Where the roadcast-graph, -trajectory, -spectral and -behavior programs are (default: this program's folder)");
  app.add_option("--replay", replay_path, "The roadcast-replay program (default: the one in this program's folder)");
  app.add_option("--bench-dir", bench_dir,
                 "Where bench_graph, bench_forecast and bench_training are (default: this program's folder, as in the build tree; they are "
                 "not installed)");
  app.add_flag("--no-benchmarks", no_benchmarks, "Leave out the Google Benchmark figures");
  app.add_option("--from-json", from_json, "Run nothing: check the targets of a report.json again and write the report files to --out")
      ->check(CLI::ExistingFile);

  loadtest::ProbeOptions probe;
  CLI::App* probe_app = app.add_subcommand("probe",
                                           "The floor's bare publisher (started by the load test itself): LoadProbe "
                                           "samples of each --size on rc/loadtest/probe");
  dds::add_common_options(*probe_app, probe.common, "roadcast-loadtest");
  probe_app->add_option("--size", probe.sizes_bytes, "Serialized bytes per sample (repeat for several)")->required();
  probe_app->add_option("--count", probe.count, "Samples per size")->check(CLI::PositiveNumber);
  probe_app->add_option("--rate", probe.rate_hz, "Samples per second")->check(CLI::PositiveNumber);
  probe_app->add_option("--wait-subscribers", probe.wait_subscribers, "Subscribers to wait for")->check(CLI::NonNegativeNumber);
  loadtest::StallOptions stall;
  CLI::App* stall_app = app.add_subcommand("stall",
                                           "A consumer that subscribes to a data topic and never reads, until "
                                           "stopped: what a hung subscriber does to RoadCast's writers");
  dds::add_common_options(*stall_app, stall.common, "roadcast-loadtest");
  stall_app->add_option("topic", stall.topic, "The topic")
      ->required()
      ->check(CLI::IsMember(
          {core::kAgentsTopic, core::kGraphTopic, core::kSpectrumForecastTopic, core::kTrajectoryForecastTopic, core::kBehaviorTopic}));
  stall_app
      ->add_option("--keep-all", stall.keep_all,
                   "Keep every sample up to this many, then refuse (never acknowledge) more: the worst reliable reader "
                   "(default: keep the last 32, like any reader)")
      ->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);

  if (*stall_app) {
    dds::setup_logging("roadcast-loadtest-stall", stall.common);
    runtime::install_stop_signal_handlers();
    return runtime::exit_code_of([&] { return loadtest::stall(stall); });
  }
  if (*probe_app) {
    dds::setup_logging("roadcast-loadtest-probe", probe.common);
    runtime::install_stop_signal_handlers();
    return runtime::exit_code_of([&] { return loadtest::publish_probes(probe); });
  }
  dds::setup_logging("roadcast-loadtest", common);
  runtime::install_stop_signal_handlers();
  return runtime::exit_code_of([&] {
    if (!from_json.empty()) {
      report::LoadTestReport r;
      if (!google::protobuf::util::JsonStringToMessage(util::read_text_file(from_json), &r).ok()) {
        throw std::runtime_error(from_json + ": not a load test report (proto/loadtest_report.proto as JSON)");
      }
      if (r.stream1_mflop_per_agent() == 0) r.set_stream1_mflop_per_agent(stream1_mflop_per_agent());
      fs::create_directories(out_dir);
      write_report(r, out_dir);
      return 0;
    }
    loadtest::LoadTestEnvironment env;
    env.domain = common.domain;
    env.dds_profile = common.dds_profile.empty() ? dds::default_dds_profile_path(false) : common.dds_profile;
    env.qos_profile = common.qos_profile_path();
    env.naming = common.naming();
    std::string keystore = common.keystore_dir();
    ::unsetenv("ROADCAST_KEYSTORE");  // the unsecured cases' processes must not inherit it
    env.service_dir = service_dir;
    env.replay_path = replay_path;
    env.self_path = fs::canonical("/proc/self/exe").string();
    env.use_running = use_running;
    if (!config_path.empty()) runtime::load_text_proto(config_path, env.config);
    runtime::check_config(env.config, config_path.empty() ? "defaults" : config_path);
    fs::create_directories(out_dir + "/logs");
    env.log_dir = fs::canonical(out_dir + "/logs").string();
    if (lyft_path.empty() && !env.config.lyft_path().empty()) {
      const fs::path p(env.config.lyft_path());
      lyft_path = fs::absolute(p).lexically_normal().string();
    }
    if (!lyft_path.empty() && !fs::exists(lyft_path)) {
      spdlog::warn("{} is absent: the Lyft cases are left out", lyft_path);
      lyft_path.clear();
    }
    auto cases = loadtest::load_matrix(env.config, lyft_path);
    loadtest::check_case_timeouts(cases, env.config);
    if (use_running) {  // the worker count and the security are whatever runs: one case per scene and rate
      std::erase_if(cases, [](const loadtest::LoadCaseSpec& c) { return c.trajectory_workers != 1 || c.secured; });
    }
    // The secured cases' environment, its credentials checked before anything runs.
    loadtest::LoadTestEnvironment secured_env = env;
    if (std::any_of(cases.begin(), cases.end(), [](const loadtest::LoadCaseSpec& c) { return c.secured; })) {
      if (keystore.empty()) keystore = throwaway_keystore(env.log_dir + "/keystore");
      security::checked_credentials(keystore, common.identity);
      secured_env.security = {keystore, common.identity};
      secured_env.dds_profile = common.dds_profile.empty() ? dds::default_dds_profile_path(true) : common.dds_profile;
    }

    report::LoadTestReport r;
    std::string command = "roadcast-loadtest";
    for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
    r.set_command(command);
    r.set_machine(loadtest::machine_description());
    r.set_build_target(runtime::build_target());
    r.set_started_utc(utc_now());
    r.set_dds_profile(
        fs::path(env.dds_profile).filename().string() +
        (secured_env.security.enabled() ? " (secured cases: " + fs::path(secured_env.dds_profile).filename().string() + ")" : ""));
    const auto start = std::chrono::steady_clock::now();
    spdlog::info("{} cases on domain {}, up to {:g} s; logs in {}", cases.size(), common.domain, env.config.max_total_s(), env.log_dir);
    {
      loadtest::LoadCaseRunner runner(env);
      std::unique_ptr<loadtest::LoadCaseRunner> secured_runner;  // its participant joins at the first secured case
      util::ProgressBar progress("load test");
      for (std::size_t i = 0; i < cases.size(); ++i) {
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (runtime::stop_requested() || elapsed > env.config.max_total_s()) {
          report::LoadCase& skipped = *r.add_cases();
          skipped.set_name(cases[i].name);
          skipped.set_note(runtime::stop_requested() ? "not run: stopped" : "not run: the run's time bound (max_total_s) was reached");
          continue;
        }
        if (cases[i].secured && !secured_runner) secured_runner = std::make_unique<loadtest::LoadCaseRunner>(secured_env);
        *r.add_cases() = (cases[i].secured ? *secured_runner : runner).run(cases[i], i, cases.size(), progress);
        const report::LoadCase& c = r.cases(r.cases_size() - 1);
        if (!c.completed()) spdlog::warn("{}: {}", c.name(), c.note());
      }
      progress.finish();
      r.set_trajectory_method(runner.method_of("roadcast-trajectory"));
      r.set_spectral_method(runner.method_of("roadcast-spectral"));
    }
    if (!no_benchmarks && !runtime::stop_requested()) {
      spdlog::info("Google Benchmark figures (bench_graph, bench_forecast)");
      for (const auto& b : run_benchmark(bench_dir + "/bench_graph",
                                         "BM_GraphStageSynthetic/agents:(50|145|270|1000)/density:15$|BM_GraphStageLyft", env.log_dir)) {
        *r.add_benchmarks() = b;
      }
      for (const auto& b : run_benchmark(bench_dir + "/bench_forecast", ".", env.log_dir)) *r.add_benchmarks() = b;
      for (const auto& b : run_benchmark(bench_dir + "/bench_training", ".", env.log_dir)) *r.add_benchmarks() = b;
      const std::vector<report::BenchmarkFigure> figures(r.benchmarks().begin(), r.benchmarks().end());
      for (const auto& t : loadtest::training_speeds(figures, pytorch_figures(env.log_dir))) *r.add_training() = t;
    }
    r.set_wall_s(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    r.set_stream1_mflop_per_agent(stream1_mflop_per_agent());
    write_report(r, out_dir);
    return 0;
  });
}

}  // namespace
}  // namespace roadcast

int main(int argc, char** argv) { return roadcast::run(argc, argv); }

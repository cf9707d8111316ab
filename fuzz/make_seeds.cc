// roadcast-fuzz-seeds: every fuzz target's seed corpus, one folder per target under OUT. From the
// source tree (--source): the shipped configs, models and DDS profiles, and the hand-written
// dataset lines of fuzz/seeds; from the synthetic generator: rc/agents, rc/graph and
// rc/spectrum_forecast samples as the services publish them; and with --data, the head of the
// first files of every recording format found there (real files, never committed), as dataset
// text and as samples. Each seed starts with the selector byte its target reads.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "autoware/tracked_objects_of_frame.h"
#include "core/topic_names.h"
#include "data/dataset_format.h"
#include "data/dataset_reader.h"
#include "dds/cdr_bytes.h"
#include "fuzz_pipeline.h"
#include "inference/spectrum_predictor_factory.h"
#include "inference/trajectory_predictor_factory.h"
#include "mcap/mcap_writer.h"
#include "roadcast_dds/autoware_perceptionPubSubTypes.h"
#include "roadcast_dds/roadcastPubSubTypes.h"
#include "runtime/service_counters.h"
#include "steps/agent_frame_conversion.h"
#include "steps/tracked_objects_message.h"

namespace roadcast::fuzz {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kSeedFrames = 25;  // 2.5 s: the models' 2 s histories fill
constexpr std::size_t kSeedAgents = 30;
constexpr std::size_t kDatasetLines = 300;
constexpr int kRecordAdvance = 10;  // 100 ms of the receiver's clock before each sample

std::string read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write_seed(const fs::path& dir, const std::string& name, const std::string& bytes) {
  fs::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary | std::ios::trunc) << bytes;
}

void add_record(std::string& records, const std::string& payload) {
  if (payload.size() > 0xffff) return;  // the record length is 16 bits
  records.push_back(static_cast<char>(kRecordAdvance));
  records.push_back(static_cast<char>(payload.size() & 0xff));
  records.push_back(static_cast<char>(payload.size() >> 8));
  records += payload;
}

// Small MCAP recordings of the scene's rc/agents, as roadcast-record writes them: ROS 2's form
// in chunks of a few frames, and the native form in one zstd chunk when the build has zstd.
void write_recording_seeds(const fs::path& dir, const std::string& name, const core::Scene& scene) {
  fs::create_directories(dir);
  for (const bool ros2 : {true, false}) {
    mcap::WriterOptions options{
        ros2 ? "ros2" : "", "roadcast-fuzz-seeds", 4096,
        !ros2 && mcap::compression_available(mcap::Compression::kZstd) ? mcap::Compression::kZstd : mcap::Compression::kNone,
        true};  // seeds are made again on every run
    mcap::McapWriter w((dir / (name + (ros2 ? "-ros2.mcap" : "-native.mcap"))).string(), options);
    const std::uint16_t schema = w.add_schema({"roadcast_msgs/msg/AgentFrame", ros2 ? "ros2msg" : "omgidl", "int64 stamp_ns\n"});
    const std::uint16_t channel = w.add_channel({ros2 ? "/roadcast/agents" : core::kAgentsTopic, "cdr", schema, {}});
    for (std::size_t i = 0; i < scene.frames.size() && i < kSeedFrames; ++i) {
      core::Frame frame = scene.frames[i];
      if (frame.agents.size() > kSeedAgents) frame.agents.resize(kSeedAgents);
      const std::string cdr =
          dds::to_cdr<::roadcast_msgs::msg::AgentFrame, ::roadcast_msgs::msg::AgentFramePubSubType>(steps::to_agent_frame(name, frame));
      const auto t = static_cast<std::uint64_t>(frame.stamp_ns);
      w.write_message(channel, static_cast<std::uint32_t>(i + 1), t, t, reinterpret_cast<const std::uint8_t*>(cdr.data()), cdr.size());
    }
  }
}

// rc/agents, the same frames as Autoware's tracker sends them, and what roadcast-graph,
// roadcast-spectral and roadcast-trajectory publish from them.
void write_sample_seeds(const fs::path& out, const std::string& name, const core::Scene& scene) {
  runtime::ServiceCounters counters;
  std::int64_t now_ns = 0;
  auto clock = [&now_ns] { return now_ns; };
  steps::GraphStep graph(config::GraphServiceConfig(), counters, clock);
  steps::SpectralStep spectral(config::SpectralServiceConfig(), inference::make_spectrum_predictor(config::SpectralServiceConfig()),
                               counters, clock);
  steps::TrajectoryStep trajectory(config::TrajectoryServiceConfig(),
                                   inference::make_trajectory_predictor(config::TrajectoryServiceConfig()), counters, clock);
  std::string agents, graphs, spectra, forecasts, tracked;
  for (std::size_t i = 0; i < scene.frames.size() && i < kSeedFrames; ++i) {
    now_ns += kRecordAdvance * 10'000'000LL;
    core::Frame frame = scene.frames[i];
    if (frame.agents.size() > kSeedAgents) frame.agents.resize(kSeedAgents);
    const ::roadcast_msgs::msg::AgentFrame a = steps::to_agent_frame(name, frame);
    add_record(agents, dds::to_cdr<::roadcast_msgs::msg::AgentFrame, ::roadcast_msgs::msg::AgentFramePubSubType>(a));
    ::autoware_perception_msgs::msg::TrackedObjects o;
    steps::to_tracked_objects_message(autoware::tracked_objects_of(frame, name, "map"), o);
    add_record(tracked,
               dds::to_cdr<::autoware_perception_msgs::msg::TrackedObjects, ::autoware_perception_msgs::msg::TrackedObjectsPubSubType>(o));
    ::roadcast_msgs::msg::TrajectoryForecast t;
    if (trajectory.process(a, t)) {
      // A record holds 64 KB: six modes of 30 steps for 8 agents are 40 KB.
      if (t.agents().size() > 8) t.agents().resize(8);
      add_record(forecasts, dds::to_cdr<::roadcast_msgs::msg::TrajectoryForecast, ::roadcast_msgs::msg::TrajectoryForecastPubSubType>(t));
    }
    ::roadcast_msgs::msg::TrafficGraph g;
    if (!graph.process(a, g)) continue;
    add_record(graphs, dds::to_cdr<::roadcast_msgs::msg::TrafficGraph, ::roadcast_msgs::msg::TrafficGraphPubSubType>(g));
    ::roadcast_msgs::msg::SpectrumForecast s;
    if (!spectral.process(g, s)) continue;
    add_record(spectra, dds::to_cdr<::roadcast_msgs::msg::SpectrumForecast, ::roadcast_msgs::msg::SpectrumForecastPubSubType>(s));
  }
  write_seed(out / "agent_frame", name, agents);
  write_seed(out / "traffic_graph", name, graphs);
  write_seed(out / "spectrum_forecast", name, spectra);
  write_seed(out / "trajectory_forecast", name, forecasts);
  write_seed(out / "tracked_objects", name, tracked);
  write_recording_seeds(out / "mcap_recording", name, scene);
}

void write_source_seeds(const fs::path& out, const fs::path& source) {
  const char* services[] = {"graph", "trajectory", "spectral", "behavior"};
  for (int i = 0; i < 4; ++i) {
    write_seed(
        out / "text_config", services[i],
        std::string(1, static_cast<char>('0' + i)) + "\n" + read_bytes(source / "deploy/config" / (std::string(services[i]) + ".pbtxt")));
  }
  const std::string stream1 = read_bytes(source / "deploy/models/stream1-synthetic.rcmodel");
  const std::string stream2 = read_bytes(source / "deploy/models/stream2-synthetic.rcmodel");
  write_seed(out / "model_file", "stream1", "0" + stream1);
  write_seed(out / "model_file", "stream1-repaired", "1" + stream1);
  write_seed(out / "model_file", "stream2", "2" + stream2);
  write_seed(out / "model_file", "stream2-repaired", "3" + stream2);
  const std::string behavior = read_bytes(source / "deploy/models/behavior-synthetic.rcmodel");
  write_seed(out / "model_file", "behavior", "4" + behavior);
  write_seed(out / "model_file", "behavior-repaired", "5" + behavior);
  for (const auto& e : fs::directory_iterator(source / "deploy/dds")) {
    write_seed(out / "dds_profile", e.path().filename().string(), read_bytes(e.path()));
  }
  for (const char* target : {"dataset_reader", "map_file", "projector_info"}) {
    for (const auto& e : fs::directory_iterator(source / "fuzz/seeds" / target)) {
      write_seed(out / target, e.path().filename().string(), read_bytes(e.path()));
    }
  }
}

std::string head(const fs::path& file, std::size_t lines) {
  std::ifstream in(file);
  std::string text, line;
  for (std::size_t i = 0; i < lines && std::getline(in, line); ++i) text += line + "\n";
  return text;
}

// The first two files of each format under `data`, as dataset text (selector: the format, and
// '8': detected) and as samples.
int write_recording_seeds(const fs::path& out, const fs::path& data) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(data)) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".csv" || ext == ".txt")) files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  // The lanelet2 maps (INTERACTION's, UTM at 0, 0: selector '0').
  for (const auto& e : fs::recursive_directory_iterator(data)) {
    if (e.is_regular_file() && e.path().extension() == ".osm")
      write_seed(out / "map_file", e.path().stem().string(), "0" + read_bytes(e.path()));
  }
  std::map<data::DatasetFormat, int> taken;
  int written = 0;
  for (const fs::path& f : files) {
    const auto format = data::detect_format(f.string());
    if (!format || taken[*format] == 2) continue;
    ++taken[*format];
    const std::string text = head(f, kDatasetLines);
    const std::string name = std::string(data::dataset_format_name(*format)) + "-" + f.stem().string();
    write_seed(out / "dataset_reader", name, std::string(1, static_cast<char>('0' + static_cast<int>(*format))) + text);
    write_seed(out / "dataset_reader", name + "-detected", "8" + text);
    std::istringstream in(text);
    core::ReadReport report;
    write_sample_seeds(out, name, data::read_scene_stream(in, f.string(), *format, report));
    ++written;
  }
  return written;
}

}  // namespace
}  // namespace roadcast::fuzz

int main(int argc, char** argv) {
  CLI::App app{"roadcast-fuzz-seeds: writes every fuzz target's seed corpus (one folder per target)."};
  std::string out, source, data;
  app.add_option("out", out, "the folder to write the corpora into")->required();
  app.add_option("--source", source, "the RoadCast source tree (configs, models, profiles, fuzz/seeds)")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--data", data, "recordings to seed from as well (../shared/data); skipped when absent");
  CLI11_PARSE(app, argc, argv);
  spdlog::set_level(spdlog::level::warn);
  namespace fs = std::filesystem;
  roadcast::fuzz::write_source_seeds(out, source);
  roadcast::fuzz::write_sample_seeds(out, "synthetic", roadcast::fuzz::small_synthetic_scene());
  if (!data.empty() && fs::is_directory(data)) {
    const int n = roadcast::fuzz::write_recording_seeds(out, data);
    spdlog::warn("roadcast-fuzz-seeds: {} recordings seeded from {}", n, data);
  } else if (!data.empty()) {
    spdlog::warn("roadcast-fuzz-seeds: {} absent: seeds from the source tree and the synthetic generator only", data);
  }
  return 0;
}

// roadcast-replay: publishes rc/agents from recordings (any supported format, or an MCAP file of
// roadcast-record's) or the synthetic generator, each scene as its own source, all scenes at once;
// at recorded pace times --rate or as fast as possible. The load generator of the load test. With
// --as tracked-objects, one scene as Autoware's tracker would publish it.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <limits>
#include <thread>

#include <spdlog/spdlog.h>

#include "autoware/tracked_objects_of_frame.h"
#include "core/wall_clock.h"
#include "data/dataset_reader.h"
#include "data/replay_schedule.h"
#include "data/synthetic_road_map.h"
#include "data/synthetic_scene.h"
#include "dds/participant.h"
#include "dds/program_options.h"
#include "dds/status_publisher.h"
#include "mcap/mcap_reader.h"
#include "roadcast_dds/autoware_perceptionPubSubTypes.h"
#include "roadcast_dds/roadcastPubSubTypes.h"
#include "runtime/config_check.h"
#include "runtime/program_setup.h"
#include "runtime/stop_signal.h"
#include "steps/agent_frame_conversion.h"
#include "steps/recorded_agent_frames.h"
#include "steps/tracked_objects_message.h"
#include "util/text_file.h"

namespace roadcast {
namespace {

// A scene to play and where its time starts: a dataset's scenes each at its first frame (all start
// at once), an MCAP recording's sources at the recording's first stamp (they keep their offsets).
struct PlayedScene {
  core::Scene scene;
  std::string source_id;
  std::int64_t origin_ns;
};

// The progress line's period.
constexpr auto kProgressPeriod = std::chrono::seconds(1);
// How long the last frames may take to be acknowledged before the participant goes away.
constexpr auto kAcknowledgmentWait = std::chrono::seconds(5);

// How the frames are played, from the flags.
struct PlayOptions {
  double rate = 1.0;
  std::int64_t max_frames = 0;
  bool recorded_stamps = false;
  int wait_subscribers = 0;
  double wait_timeout_s = 30.0;
  int domain = 0;
};

// Plays the schedule on `writer`: each frame due at its time in the schedule over the rate
// (data/replay_schedule.h), numbered per source and stamped, handed to `send` with its scene.
template <typename Writer, typename Send>
void play(Writer& writer, const std::string& topic, data::ReplaySchedule& schedule, std::size_t sources, const PlayOptions& o, Send send) {
  if (o.wait_subscribers > 0) {
    spdlog::info("waiting for {} subscriber(s) on {}", o.wait_subscribers, topic);
    if (!dds::wait_for_matched(writer, o.wait_subscribers, std::chrono::milliseconds(static_cast<int>(o.wait_timeout_s * 1000)))) {
      throw std::runtime_error("no subscriber matched within " + std::to_string(o.wait_timeout_s) + " s");
    }
  }
  spdlog::info("replaying {} source(s) on {} at {} on domain {}", sources, topic,
               o.rate > 0 ? fmt::format("{}x recorded pace", o.rate) : std::string("full speed"), o.domain);
  std::vector<std::uint64_t> sequences(sources, 0);
  const auto start = std::chrono::steady_clock::now();
  auto last_report = start;
  std::int64_t sent = 0, sent_at_report = 0;
  while (!runtime::stop_requested() && (o.max_frames == 0 || sent < o.max_frames)) {
    const std::optional<data::ReplaySchedule::Due> due = schedule.next();
    if (!due) break;
    if (o.rate > 0) std::this_thread::sleep_until(start + std::chrono::nanoseconds(static_cast<std::int64_t>(due->at_ns / o.rate)));
    core::Frame frame = *due->frame;
    frame.stamp_ns = o.recorded_stamps ? frame.stamp_ns + due->loop_offset_ns : core::wall_clock_ns();
    frame.sequence = sequences[due->source]++;
    send(due->source, frame);
    ++sent;
    const auto now = std::chrono::steady_clock::now();
    if (now - last_report >= kProgressPeriod) {
      const double dt = std::chrono::duration<double>(now - last_report).count();
      spdlog::info("sent {} frames ({:.1f} frames/s), {} subscriber(s)", sent, (sent - sent_at_report) / dt, writer.matched());
      last_report = now;
      sent_at_report = sent;
    }
  }
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  spdlog::info("done: {} frames in {:.2f} s ({:.1f} frames/s)", sent, total_s, total_s > 0 ? sent / total_s : 0.0);
  // Let reliable delivery finish before the participant goes away.
  if (!writer.wait_for_acknowledgments(kAcknowledgmentWait)) spdlog::warn("not every subscriber acknowledged the last frames");
}

int run(int argc, char** argv) {
  CLI::App app{
      "roadcast-replay: publishes rc/agents from datasets or synthetic traffic. Each scene (file) is one "
      "source, named after its file; all play at once."};
  dds::CommonOptions common;
  std::vector<std::string> paths;
  bool synthetic = false, loop = false;
  std::string format_name, source_prefix;
  PlayOptions play_options;
  std::string as = "agents";
  std::string tracker_topic = core::kAutowareTrackedObjectsTopic, map_frame = "map";
  std::size_t max_scenes = 16;
  int synthetic_sources = 1;
  config::SyntheticConfig synthetic_config;
  int agents = synthetic_config.agents();
  std::uint64_t seed = synthetic_config.seed();
  double duration_s = synthetic_config.duration_s();
  std::string write_map;
  dds::add_common_options(app, common, "roadcast-replay");
  app.add_option("paths", paths,
                 "Dataset files or folders, or MCAP recordings (roadcast-record's; their rc/agents, either naming, each "
                 "source as recorded: with --recorded-stamps, a regression fixture for the services)");
  app.add_flag("--synthetic", synthetic, "Replay synthetic traffic (the default without paths)");
  app.add_option("--synthetic-sources", synthetic_sources, "Synthetic: independent scenes (seeds seed, seed+1, ...)")
      ->check(CLI::Range(1, 1000));
  app.add_option("--agents", agents, "Synthetic: agents per scene")->check(CLI::Range(1, 100000));
  app.add_option("--seed", seed, "Synthetic: seed");
  app.add_option("--duration", duration_s, "Synthetic: seconds per scene")->check(CLI::PositiveNumber);
  app.add_option("--write-map", write_map,
                 "Synthetic: write the synthetic road as a lanelet2 map to this .osm file (LOCAL projector: local_x, local_y), "
                 "and map_projector_info.yaml beside it, then exit without publishing");
  app.add_option("--format", format_name, "Dataset format instead of detection")->check(CLI::IsMember(data::dataset_format_names()));
  app.add_option("--as", as,
                 "agents: rc/agents frames, each scene its own source. tracked-objects: one scene as Autoware's tracker "
                 "publishes it (autoware_perception_msgs/msg/TrackedObjects on --tracker-topic; UUIDs from the scene and "
                 "track ids, the class's label, a box of the class's height, in --map-frame)")
      ->check(CLI::IsMember({"agents", "tracked-objects"}));
  app.add_option("--tracker-topic", tracker_topic, "--as tracked-objects: the DDS topic (Autoware's tracker's by default)");
  app.add_option("--map-frame", map_frame, "--as tracked-objects: header.frame_id of every message");
  app.add_option("--rate", play_options.rate, "Pace as a multiple of the recorded one; 0 = as fast as possible")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--loop", loop, "Start over at the end");
  app.add_option("--max-frames", play_options.max_frames, "Stop after this many frames in all (0 = no limit)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--max-scenes", max_scenes, "Scenes played at once, at most")->check(CLI::PositiveNumber);
  app.add_option("--source-prefix", source_prefix, "Put this before every source id (tell runs apart)");
  app.add_flag("--recorded-stamps", play_options.recorded_stamps,
               "Keep the recorded stamps (default: stamp each frame with the wall clock as it is sent)");
  app.add_option("--wait-subscribers", play_options.wait_subscribers, "Wait for this many subscribers before sending")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--wait-timeout", play_options.wait_timeout_s, "Seconds to wait for them")->check(CLI::PositiveNumber);
  CLI11_PARSE(app, argc, argv);
  dds::setup_logging("roadcast-replay", common);
  runtime::install_stop_signal_handlers();

  return runtime::exit_code_of([&] {
    std::vector<PlayedScene> scenes;
    auto add_dataset_scene = [&](core::Scene s) {
      std::string id = source_prefix + std::filesystem::path(s.name).filename().string();
      const std::int64_t origin = s.frames.empty() ? 0 : s.frames.front().stamp_ns;
      scenes.push_back({std::move(s), std::move(id), origin});
    };
    if (!write_map.empty() && !paths.empty()) throw std::runtime_error("--write-map writes the synthetic road's map: give it no paths");
    if (synthetic || paths.empty()) {
      synthetic_config.set_agents(agents);
      synthetic_config.set_duration_s(duration_s);
      runtime::check_config(synthetic_config, "the synthetic flags");
      if (!write_map.empty()) {
        const std::filesystem::path map_path(write_map);
        util::write_text_file(map_path.string(), data::synthetic_road_map_osm(synthetic_config));
        util::write_text_file((map_path.parent_path() / "map_projector_info.yaml").string(), data::kSyntheticRoadProjectorInfo);
        spdlog::info("wrote the synthetic road's map to {} (and map_projector_info.yaml beside it)", write_map);
        return 0;
      }
      for (int i = 0; i < synthetic_sources; ++i) {
        synthetic_config.set_seed(seed + static_cast<std::uint64_t>(i));
        add_dataset_scene(data::generate_synthetic_scene(synthetic_config).scene);
      }
    }
    const auto format = format_name.empty() ? std::nullopt : data::dataset_format_from_name(format_name);
    for (const std::string& path : paths) {
      core::ReadReport report;
      if (!format && mcap::is_mcap_file(path)) {
        std::vector<core::Scene> recorded = steps::read_recorded_agent_frames(path, report);
        std::int64_t origin = std::numeric_limits<std::int64_t>::max();
        for (const core::Scene& s : recorded) origin = std::min(origin, s.frames.front().stamp_ns);
        for (core::Scene& s : recorded) {
          std::string id = source_prefix + s.name;
          scenes.push_back({std::move(s), std::move(id), origin});
        }
      } else {
        for (core::Scene& s : data::read_dataset(path, format, report)) add_dataset_scene(std::move(s));
      }
      if (report.error_count > 0) {
        spdlog::warn("{}: {} malformed or refused lines skipped{}", path, report.error_count,
                     report.errors.empty() ? "" : ", the first: " + report.errors.front());
      }
    }
    scenes.erase(std::remove_if(scenes.begin(), scenes.end(), [](const PlayedScene& s) { return s.scene.frames.empty(); }), scenes.end());
    if (scenes.size() > max_scenes) {
      spdlog::warn("{} scenes; playing the first {} (--max-scenes)", scenes.size(), max_scenes);
      scenes.resize(max_scenes);
    }
    if (scenes.empty()) throw std::runtime_error("nothing to replay");

    if (as == "tracked-objects" && scenes.size() > 1) {
      throw std::runtime_error(std::to_string(scenes.size()) +
                               " scenes: --as tracked-objects plays one (a tracker is one scene; --max-scenes 1)");
    }

    std::vector<data::ReplaySchedule::Source> sources;
    for (const PlayedScene& s : scenes) sources.push_back({&s.scene, s.origin_ns});
    data::ReplaySchedule schedule(std::move(sources), loop);
    play_options.domain = common.domain;
    dds::DdsParticipant participant = common.participant();
    if (as == "tracked-objects") {
      namespace ap = ::autoware_perception_msgs::msg;
      dds::Writer<ap::TrackedObjects, ap::TrackedObjectsPubSubType> writer(participant, tracker_topic);
      ap::TrackedObjects sample;  // reused frame after frame
      play(writer, tracker_topic, schedule, scenes.size(), play_options, [&](std::size_t source, const core::Frame& frame) {
        steps::to_tracked_objects_message(autoware::tracked_objects_of(frame, scenes[source].source_id, map_frame), sample);
        writer.write(sample);
      });
    } else {
      dds::Writer<::roadcast_msgs::msg::AgentFrame, ::roadcast_msgs::msg::AgentFramePubSubType> writer(participant, core::kAgentsTopic);
      play(writer, core::kAgentsTopic, schedule, scenes.size(), play_options, [&](std::size_t source, const core::Frame& frame) {
        ::roadcast_msgs::msg::AgentFrame sample = steps::to_agent_frame(scenes[source].source_id, frame);
        writer.write(sample);
      });
    }
    return 0;
  });
}

}  // namespace
}  // namespace roadcast

int main(int argc, char** argv) { return roadcast::run(argc, argv); }

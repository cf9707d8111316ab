// roadcast-record [TOPIC...] --out FILE.mcap: records RoadCast's topics (all by default) into an
// indexed, chunked MCAP file as the samples arrive, until stopped (or --duration, --count). Under
// ROS 2's naming the file follows MCAP's ros2 profile (topics /roadcast/<name>, ros2msg schemas
// from the roadcast_msgs package, offered_qos_profiles), so ROS 2 and Foxglove tools read it as a
// rosbag2 recording; under the native naming the channels keep the DDS names (rc/<name>) with the
// IDL as an omgidl schema. Messages are CDR as a Fast DDS writer serializes them.
#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>
#include <thread>
#include <vector>

#include <spdlog/spdlog.h>

#include "core/wall_clock.h"
#include "dds/cdr_bytes.h"
#include "dds/participant.h"
#include "dds/program_options.h"
#include "dds/status_publisher.h"
#include "mcap/ros2msg_schema.h"
#include "mcap/topic_recording.h"
#include "roadcast_dds/autoware_perceptionPubSubTypes.h"
#include "roadcast_dds/roadcastPubSubTypes.h"
#include "runtime/config_check.h"
#include "runtime/program_setup.h"
#include "runtime/stop_signal.h"
#include "schema_texts.h"

namespace roadcast {
namespace {

struct RecordOptions {
  std::vector<std::string> topics;
  std::string out;
  std::uint64_t chunk_size_bytes = 1u << 20;
  double chunk_age_s = 1.0;
  std::string compression = "none";
  bool overwrite = false;
  std::uint64_t count = 0;  // 0: until stopped
  double duration_s = 0;    // 0: until stopped
};

// One topic's reader, its samples serialized again and recorded.
class RecordedTopic {
 public:
  virtual ~RecordedTopic() = default;
};

template <typename T, typename PubSubType>
class TypedRecordedTopic : public RecordedTopic {
 public:
  TypedRecordedTopic(dds::DdsParticipant& participant, const std::string& topic, const std::string& channel_topic, mcap::Schema schema,
                     mcap::TopicRecording& recording, std::atomic<std::uint64_t>& recorded)
      : channel_topic_(channel_topic), schema_(std::move(schema)), recording_(recording), recorded_(recorded), reader_(participant, topic) {
    reader_.on_data([this] { take_all(); });
  }

 private:
  void take_all() {
    std::int64_t source_ns = 0;
    while (reader_.take(sample_, source_ns)) {
      const auto log_ns = static_cast<std::uint64_t>(core::wall_clock_ns());
      const auto* payload = serializer_.serialize(sample_);
      if (payload == nullptr) {
        spdlog::warn("{}: a sample that does not serialize again was not recorded", channel_topic_);
        continue;
      }
      recording_.record(channel_topic_, schema_, log_ns, source_ns > 0 ? static_cast<std::uint64_t>(source_ns) : log_ns, payload->data,
                        payload->length);
      recorded_.fetch_add(1, std::memory_order_relaxed);
    }
  }

  std::string channel_topic_;
  mcap::Schema schema_;
  mcap::TopicRecording& recording_;
  std::atomic<std::uint64_t>& recorded_;
  T sample_;
  dds::CdrSerializer<T, PubSubType> serializer_;
  dds::Reader<T, PubSubType> reader_;  // last: its callbacks use the members above
};

struct TopicType {
  const char* topic;
  const char* package;
  const char* type;             // the IDL's and the message package's name
  const std::string& (*idl)();  // the IDL file that defines it, whole (schema_texts.h)
};
const TopicType kTopicTypes[] = {
    {core::kAgentsTopic, "roadcast_msgs", "AgentFrame", schemas::roadcast_idl},
    {core::kGraphTopic, "roadcast_msgs", "TrafficGraph", schemas::roadcast_idl},
    {core::kSpectrumForecastTopic, "roadcast_msgs", "SpectrumForecast", schemas::roadcast_idl},
    {core::kTrajectoryForecastTopic, "roadcast_msgs", "TrajectoryForecast", schemas::roadcast_idl},
    {core::kBehaviorTopic, "roadcast_msgs", "BehaviorForecast", schemas::roadcast_idl},
    {core::kStatusTopic, "roadcast_msgs", "ServiceStatus", schemas::roadcast_idl},
    // roadcast-autoware's default output topic, whatever the naming.
    {core::kAutowareObjectsTopic, "autoware_perception_msgs", "PredictedObjects", schemas::autoware_perception_idl},
    // Autoware's tracker's default topic: what roadcast-autoware-input reads.
    {core::kAutowareTrackedObjectsTopic, "autoware_perception_msgs", "TrackedObjects", schemas::autoware_perception_idl},
};

const TopicType& type_of(const std::string& topic) {
  for (const TopicType& t : kTopicTypes) {
    if (topic == t.topic) return t;
  }
  throw std::invalid_argument("not a RoadCast topic: " + topic);
}

// The schema of a topic's type in the file's form: ros2msg under ROS 2's naming, omgidl (the
// type's IDL file, whole) otherwise.
mcap::Schema schema_of(const TopicType& t, core::TopicNaming naming) {
  const std::string package = t.package;
  if (naming == core::TopicNaming::kRos2) {
    const std::string name = package + "/msg/" + t.type;
    return {name, "ros2msg", mcap::ros2msg_schema(name, schemas::ros2_message_definitions())};
  }
  return {package + "::msg::" + t.type, "omgidl", t.idl()};
}

// The channel's topic: ROS 2's name (/roadcast/agents, /perception/object_recognition/objects) under
// its naming, the DDS name otherwise.
std::string channel_topic_of(const std::string& topic, core::TopicNaming naming) {
  return naming == core::TopicNaming::kRos2 ? core::ros2_topic_name(topic) : topic;
}

std::unique_ptr<RecordedTopic> record_topic(dds::DdsParticipant& participant, const std::string& topic, core::TopicNaming naming,
                                            mcap::TopicRecording& recording, std::atomic<std::uint64_t>& recorded) {
  using namespace ::roadcast_msgs::msg;
  const TopicType& t = type_of(topic);
  const std::string type = t.type;
  const std::string channel = channel_topic_of(topic, naming);
  mcap::Schema schema = schema_of(t, naming);
  if (type == "AgentFrame")
    return std::make_unique<TypedRecordedTopic<AgentFrame, AgentFramePubSubType>>(participant, topic, channel, schema, recording, recorded);
  if (type == "TrafficGraph")
    return std::make_unique<TypedRecordedTopic<TrafficGraph, TrafficGraphPubSubType>>(participant, topic, channel, schema, recording,
                                                                                      recorded);
  if (type == "SpectrumForecast")
    return std::make_unique<TypedRecordedTopic<SpectrumForecast, SpectrumForecastPubSubType>>(participant, topic, channel, schema,
                                                                                              recording, recorded);
  if (type == "TrajectoryForecast")
    return std::make_unique<TypedRecordedTopic<TrajectoryForecast, TrajectoryForecastPubSubType>>(participant, topic, channel, schema,
                                                                                                  recording, recorded);
  if (type == "PredictedObjects") {
    using namespace ::autoware_perception_msgs::msg;
    return std::make_unique<TypedRecordedTopic<PredictedObjects, PredictedObjectsPubSubType>>(participant, topic, channel, schema,
                                                                                              recording, recorded);
  }
  if (type == "TrackedObjects") {
    using namespace ::autoware_perception_msgs::msg;
    return std::make_unique<TypedRecordedTopic<TrackedObjects, TrackedObjectsPubSubType>>(participant, topic, channel, schema, recording,
                                                                                          recorded);
  }
  if (type == "BehaviorForecast")
    return std::make_unique<TypedRecordedTopic<BehaviorForecast, BehaviorForecastPubSubType>>(participant, topic, channel, schema,
                                                                                              recording, recorded);
  return std::make_unique<TypedRecordedTopic<ServiceStatus, ServiceStatusPubSubType>>(participant, topic, channel, schema, recording,
                                                                                      recorded);
}

int run(int argc, char** argv) {
  CLI::App app{
      "roadcast-record: records RoadCast's topics into an indexed, chunked MCAP file (under ROS 2's naming, "
      "one that ROS 2's and Foxglove's tools read as a rosbag2 recording). Stops on SIGINT/SIGTERM, --duration "
      "or --count and finishes the file; a recorder killed outright leaves every chunk it completed readable."};
  dds::CommonOptions common;
  RecordOptions o;
  std::vector<std::string> all;
  for (const TopicType& t : kTopicTypes) all.push_back(t.topic);
  dds::add_common_options(app, common, "roadcast-record");
  app.add_option("topics", o.topics,
                 "Topics to record, by their native names (default: all eight: RoadCast's six, roadcast-autoware's default output "
                 "and Autoware's tracker's default topic)")
      ->check(CLI::IsMember(all));
  app.add_option("--out", o.out, "The MCAP file to write (an existing one is refused unless --overwrite)")->required();
  app.add_flag("--overwrite", o.overwrite, "Replace the --out file if it exists");
  app.add_option("--chunk-size", o.chunk_size_bytes, "Close a chunk once its records reach this many bytes (uncompressed)")
      ->check(CLI::Range(std::uint64_t{1024}, std::uint64_t{64} << 20));
  app.add_option("--chunk-age", o.chunk_age_s,
                 "Close a chunk once it is this many seconds old (the recorder's clock): at most this much is lost if the "
                 "recorder is killed")
      ->check(CLI::Range(0.01, 3600.0));
  app.add_option("--compression", o.compression, "Chunk compression: none or zstd")->check(CLI::IsMember({"none", "zstd"}));
  app.add_option("--count", o.count, "Stop after this many messages in all (0: until stopped)");
  app.add_option("--duration", o.duration_s, "Stop after this many seconds (0: until stopped)")->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);
  dds::setup_logging("roadcast-record", common);
  runtime::install_stop_signal_handlers();
  if (o.topics.empty()) o.topics = all;

  return runtime::exit_code_of([&] {
    const core::TopicNaming naming = common.naming();
    mcap::WriterOptions writer;
    writer.profile = naming == core::TopicNaming::kRos2 ? "ros2" : "";
    writer.library = "roadcast-record";
    writer.chunk_size_bytes = o.chunk_size_bytes;
    writer.compression = mcap::compression_from_name(o.compression);
    writer.replace_existing = o.overwrite;
    if (!o.overwrite && std::filesystem::exists(o.out)) {
      throw runtime::ConfigError(o.out + " exists: roadcast-record replaces a file only with --overwrite");
    }
    // Every topic's schema is resolved before anything joins the domain.
    for (const std::string& topic : o.topics) schema_of(type_of(topic), naming);
    mcap::TopicRecording recording(
        o.out, writer, std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(o.chunk_age_s)));
    std::map<std::string, std::string> channel_of_wire;  // wire topic -> channel topic
    for (const std::string& topic : o.topics) channel_of_wire[core::wire_topic_name(topic, naming)] = channel_topic_of(topic, naming);

    dds::DdsParticipant participant = common.participant(naming);
    participant.on_writer_discovery([&](const dds::DiscoveredWriter& w) {
      const auto it = channel_of_wire.find(w.wire_topic);
      if (it == channel_of_wire.end()) return;
      if (w.removed) {
        recording.forget_writer(it->second, w.guid);
      } else {
        recording.offer(it->second, w.guid, w.qos);
      }
      spdlog::info("{}: writer {} {}", it->second, w.guid, w.removed ? "left" : "discovered");
    });
    std::atomic<std::uint64_t> recorded = 0;
    std::vector<std::unique_ptr<RecordedTopic>> readers;
    for (const std::string& topic : o.topics) readers.push_back(record_topic(participant, topic, naming, recording, recorded));
    spdlog::info("recording {} topic(s) into {}", o.topics.size(), o.out);

    const auto start = std::chrono::steady_clock::now();
    auto last_progress = start;
    while (!runtime::stop_requested() && !recording.failure()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      const auto now = std::chrono::steady_clock::now();
      recording.close_chunk_if_old(now);
      if (o.count > 0 && recorded.load() >= o.count) break;
      if (o.duration_s > 0 && now - start >= std::chrono::duration<double>(o.duration_s)) break;
      if (now - last_progress >= std::chrono::seconds(5)) {
        last_progress = now;
        const auto s = recording.statistics();
        spdlog::info("{} messages, {} chunks, {:.1f} MB written", s.message_count, s.chunk_count, static_cast<double>(s.file_bytes) * 1e-6);
      }
    }
    readers.clear();  // no callback records after this
    const bool finished = recording.close();
    const auto s = recording.statistics();
    const std::string holds = fmt::format("{}: {} messages in {} chunks, {:.1f} MB", o.out, s.message_count, s.chunk_count,
                                          static_cast<double>(s.file_bytes) * 1e-6);
    if (const auto failure = recording.failure()) {
      spdlog::error("recording stopped: {}; {} ({})", *failure, holds,
                    finished ? "finished over its whole chunks" : "its whole chunks, without a summary: a streaming reader reads them");
      return 1;
    }
    spdlog::info("{}", holds);
    return 0;
  });
}

}  // namespace
}  // namespace roadcast

int main(int argc, char** argv) { return roadcast::run(argc, argv); }

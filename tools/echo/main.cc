// roadcast-echo TOPIC: prints every sample of a RoadCast topic (or of roadcast-autoware's default
// output) as a readable line or a JSON line,
// with its age against its source frame's stamp, and the health events of its writers
// (liveliness changes; with --deadline, missed deadlines).
#include <chrono>
#include <iostream>
#include <mutex>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/wall_clock.h"
#include "dds/participant.h"
#include "dds/program_options.h"
#include "dds/status_publisher.h"
#include "roadcast_dds/autoware_perceptionPubSubTypes.h"
#include "roadcast_dds/roadcastPubSubTypes.h"
#include "runtime/program_setup.h"
#include "runtime/stop_signal.h"
#include "steps/sample_json.h"
#include "util/printable.h"

namespace roadcast {
namespace {

struct EchoOptions {
  bool json = false;
  std::uint64_t every = 1;    // print one sample in this many
  std::uint64_t count = 0;    // 0: until stopped
  double timeout_s = 0;       // 0: none
  double deadline_s = 0;      // requested deadline; 0: none
  double liveliness_s = 0.5;  // requested liveliness lease; 0: none
};

// Samples and events print from two threads (the events come on Fast DDS's): one line at a time.
std::mutex output_mutex;

void print(const std::string& line) {
  std::lock_guard lock(output_mutex);
  std::cout << line << "\n";
  std::cout.flush();
}

// The writers' liveliness and the requested deadline, as lines or JSON lines of their own.
dds::ReaderEvents event_printer(const std::string& topic, const EchoOptions& o) {
  dds::ReaderEvents events;
  events.liveliness = [topic, json = o.json](int alive, int not_alive) {
    print(json ? nlohmann::json{{"topic", topic}, {"event", "liveliness_changed"}, {"alive", alive}, {"not_alive", not_alive}}.dump()
               : fmt::format("{} liveliness: {} writer(s) alive, {} not alive", topic, alive, not_alive));
  };
  events.deadline_missed = [topic, json = o.json](std::uint64_t total) {
    print(json ? nlohmann::json{{"topic", topic}, {"event", "deadline_missed"}, {"total", total}}.dump()
               : fmt::format("{} deadline missed ({} in all)", topic, total));
  };
  events.incompatible_qos = [topic, json = o.json](int policy) {
    print(json ? nlohmann::json{{"topic", topic}, {"event", "incompatible_qos"}, {"policy_id", policy}}.dump()
               : fmt::format("{} a writer offers less than requested (QoS policy {}): not matched", topic, policy));
  };
  return events;
}

// Returns the process exit code: 0, or 1 when --count samples did not arrive within --timeout.
template <typename T, typename PubSubType>
int echo(dds::DdsParticipant& participant, const std::string& topic, const EchoOptions& o,
         const eprosima::fastdds::dds::DataReaderQos& qos) {
  dds::Reader<T, PubSubType> reader(participant, topic, qos);
  reader.listen(event_printer(topic, o));
  const auto start = std::chrono::steady_clock::now();
  std::uint64_t seen = 0, received = 0;
  T sample;
  while (!runtime::stop_requested()) {
    if (o.timeout_s > 0 && std::chrono::steady_clock::now() - start > std::chrono::duration<double>(o.timeout_s)) break;
    reader.wait(std::chrono::milliseconds(100));
    while (reader.take(sample)) {
      const double age_ms = static_cast<double>(core::wall_clock_ns() - steps::stamp_ns_of(sample)) * 1e-6;
      ++received;
      if ((received - 1) % o.every != 0) continue;
      if (o.json) {
        nlohmann::json j = steps::to_json(sample);
        j["topic"] = topic;
        j["age_ms"] = age_ms;
        // A string that is not UTF-8 (a hostile source's id) is written with U+FFFD, not refused.
        print(j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
      } else {
        // Control bytes escaped: a sample's strings must not forge lines or drive the terminal.
        print(util::printable(fmt::format("{} {} age {:.2f} ms", topic, steps::summary(sample), age_ms), std::string::npos));
      }
      if (o.count > 0 && ++seen >= o.count) return 0;
    }
  }
  return o.count > 0 ? 1 : 0;
}

int run(int argc, char** argv) {
  CLI::App app{
      "roadcast-echo: subscribes to a RoadCast topic and prints its samples, each with its age (now minus the "
      "stamp of the source frame it came from)."};
  dds::CommonOptions common;
  common.log_level = "warn";
  std::string topic;
  EchoOptions o;
  dds::add_common_options(app, common, "roadcast-echo");
  app.add_option("topic", topic, "Topic to print")
      ->required()
      ->check(CLI::IsMember({core::kAgentsTopic, core::kGraphTopic, core::kSpectrumForecastTopic, core::kTrajectoryForecastTopic,
                             core::kBehaviorTopic, core::kStatusTopic, core::kAutowareObjectsTopic, core::kAutowareTrackedObjectsTopic}));
  app.add_flag("--json", o.json, "One JSON object per line instead of a summary line");
  app.add_option("--every", o.every, "Print one sample in this many (the others are still received)")->check(CLI::PositiveNumber);
  app.add_option("--count", o.count, "Exit after this many samples (exit code 1 if --timeout passes first)");
  app.add_option("--timeout", o.timeout_s, "Exit after this many seconds")->check(CLI::NonNegativeNumber);
  app.add_option("--deadline", o.deadline_s,
                 "Request this deadline (s) on a data topic and print a line whenever a sample is later (the "
                 "services offer 1 s: deploy/dds/roadcast-qos.xml)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--liveliness", o.liveliness_s,
                 "Request this liveliness lease (s) and print a line whenever a writer's liveliness changes: a writer "
                 "that died is reported within it. The services offer 0.5 s (deploy/dds/roadcast-qos.xml); a "
                 "writer offering a longer lease does not match (a line says so). 0: none")
      ->check(CLI::NonNegativeNumber);
  CLI11_PARSE(app, argc, argv);
  dds::setup_logging("roadcast-echo", common);
  runtime::install_stop_signal_handlers();
  if (o.deadline_s > 0 && topic == core::kStatusTopic) {
    std::cerr << "--deadline is for the data topics (rc/status comes once a period per service)\n";
    return 2;
  }
  return runtime::exit_code_of([&] {
    dds::DdsParticipant participant = common.participant();
    const auto qos = dds::requesting(participant.reader_qos(topic), o.deadline_s, o.liveliness_s);
    using namespace ::roadcast_msgs::msg;
    if (topic == core::kAgentsTopic) return echo<AgentFrame, AgentFramePubSubType>(participant, topic, o, qos);
    if (topic == core::kGraphTopic) return echo<TrafficGraph, TrafficGraphPubSubType>(participant, topic, o, qos);
    if (topic == core::kSpectrumForecastTopic) {
      return echo<SpectrumForecast, SpectrumForecastPubSubType>(participant, topic, o, qos);
    }
    if (topic == core::kTrajectoryForecastTopic) {
      return echo<TrajectoryForecast, TrajectoryForecastPubSubType>(participant, topic, o, qos);
    }
    if (topic == core::kAutowareObjectsTopic) {
      using ::autoware_perception_msgs::msg::PredictedObjects;
      using ::autoware_perception_msgs::msg::PredictedObjectsPubSubType;
      return echo<PredictedObjects, PredictedObjectsPubSubType>(participant, topic, o, qos);
    }
    if (topic == core::kAutowareTrackedObjectsTopic) {
      using ::autoware_perception_msgs::msg::TrackedObjects;
      using ::autoware_perception_msgs::msg::TrackedObjectsPubSubType;
      return echo<TrackedObjects, TrackedObjectsPubSubType>(participant, topic, o, qos);
    }
    if (topic == core::kBehaviorTopic) {
      return echo<BehaviorForecast, BehaviorForecastPubSubType>(participant, topic, o, qos);
    }
    return echo<ServiceStatus, ServiceStatusPubSubType>(participant, topic, o, qos);
  });
}

}  // namespace
}  // namespace roadcast

int main(int argc, char** argv) { return roadcast::run(argc, argv); }

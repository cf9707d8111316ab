// roadcast-autoware: rc/agents and rc/trajectory_forecast in, Autoware's
// autoware_perception_msgs/msg/PredictedObjects out (default topic
// rt/perception/object_recognition/objects): each frame once its agents and every shard of its
// forecasts are in (autoware::AdapterStage), as Autoware's planning reads predicted objects. With a
// tracker configured, its TrackedObjects too: the frames of its source go out with its identities.
#include <memory>
#include <variant>

#include <spdlog/spdlog.h>

#include "dds/program_options.h"
#include "dds/service_command_line.h"
#include "dds/service_loop.h"
#include "roadcast_dds/autoware_perceptionPubSubTypes.h"
#include "roadcast_dds/roadcastPubSubTypes.h"
#include "runtime/config_string_checks.h"
#include "runtime/program_setup.h"
#include "steps/autoware_step.h"

namespace roadcast {
namespace {

namespace rc = ::roadcast_msgs::msg;
namespace ap = ::autoware_perception_msgs::msg;
using Input = std::variant<rc::AgentFrame, rc::TrajectoryForecast, ap::TrackedObjects>;

int run(int argc, char** argv) {
  CLI::App app{
      "roadcast-autoware: publishes RoadCast's forecasts as Autoware's autoware_perception_msgs/msg/PredictedObjects "
      "(default DDS topic rt/perception/object_recognition/objects, the ROS 2 topic "
      "/perception/object_recognition/objects): every agent of a frame of rc/agents with one predicted path per mode "
      "of its rc/trajectory_forecast, once the frame's agents and all its forecast shards are in."};
  dds::ServiceCommandLine<config::AutowareAdapterConfig> cli(app, "roadcast-autoware",
                                                             "AutowareAdapterConfig (proto/autoware_adapter_config.proto)");
  CLI11_PARSE(app, argc, argv);

  return runtime::exit_code_of([&] {
    const config::AutowareAdapterConfig config = cli.start();
    runtime::check_foreign_topic(config.output_topic(), "output_topic", cli.config_origin());
    if (config.has_tracker()) {
      runtime::check_foreign_topic(config.tracker().topic(), "tracker.topic", cli.config_origin());
      runtime::check_source_id(config.tracker().source_id(), config.sources().max_source_id_length(), "tracker.source_id",
                               cli.config_origin());
    }
    const dds::CommonOptions& common = cli.common();
    runtime::ServiceCounters counters;
    steps::AutowareStep step(config, counters);

    dds::DdsParticipant participant = common.participant(cli.naming(config));
    dds::Reader<rc::AgentFrame, rc::AgentFramePubSubType> agents(participant, core::kAgentsTopic);
    dds::Reader<rc::TrajectoryForecast, rc::TrajectoryForecastPubSubType> forecasts(participant, core::kTrajectoryForecastTopic);
    std::unique_ptr<dds::Reader<ap::TrackedObjects, ap::TrackedObjectsPubSubType>> tracked;
    if (config.has_tracker()) {
      tracked = std::make_unique<dds::Reader<ap::TrackedObjects, ap::TrackedObjectsPubSubType>>(participant, config.tracker().topic());
    }
    dds::Writer<ap::PredictedObjects, ap::PredictedObjectsPubSubType> output(participant, config.output_topic());
    dds::StatusPublisher status(participant, "roadcast-autoware", config.instance(), "autoware-predicted-objects", counters,
                                config.status_period_s());
    spdlog::info("roadcast-autoware on domain {} ({}): {} and {} to {} (frame {})", common.domain, common.profile_path(),
                 core::kAgentsTopic, core::kTrajectoryForecastTopic, config.output_topic(), config.frame_id());

    const auto pending = dds::pending_samples<Input>(config.sources());
    dds::queue_arrivals(agents, pending, counters, config.sources(), dds::LetGo::kCountAsDropped);
    dds::queue_arrivals(forecasts, pending, counters, config.sources(), dds::LetGo::kCountAsDropped);
    if (tracked) {
      spdlog::info("the tracker's identities from {} for the frames of source '{}'", config.tracker().topic(),
                   config.tracker().source_id());
      dds::queue_arrivals(*tracked, pending, counters, config.sources(), dds::LetGo::kCountAsDropped);
    }
    ap::PredictedObjects message;  // reused frame after frame
    dds::serve_pending<Input>(
        *pending, status, counters,
        [&](Input& sample) {
          if (!std::visit([&](const auto& s) { return step.process(s, message); }, sample)) return false;
          if (!output.write(message)) counters.event(core::ServiceEvent::kWriteFailed);
          return true;
        },
        [&] { step.housekeeping(); },
        [] {
          return dds::undecodable_count<rc::AgentFramePubSubType>() + dds::undecodable_count<rc::TrajectoryForecastPubSubType>() +
                 dds::undecodable_count<ap::TrackedObjectsPubSubType>();
        });
    spdlog::info("roadcast-autoware stopped");
    return 0;
  });
}

}  // namespace
}  // namespace roadcast

int main(int argc, char** argv) { return roadcast::run(argc, argv); }

// roadcast-autoware-input: Autoware's tracker's autoware_perception_msgs/msg/TrackedObjects in
// (default topic rt/perception/object_recognition/tracking/objects, Autoware's QoS: reliable,
// volatile, depth 1), each message out as the next rc/agents frame of one source
// (steps::TrackerInputStep), so RoadCast's services forecast what the tracker tracks.
#include <spdlog/spdlog.h>

#include "dds/program_options.h"
#include "dds/service_command_line.h"
#include "dds/service_loop.h"
#include "roadcast_dds/autoware_perceptionPubSubTypes.h"
#include "roadcast_dds/roadcastPubSubTypes.h"
#include "runtime/config_string_checks.h"
#include "runtime/program_setup.h"
#include "steps/tracker_input_step.h"

namespace roadcast {
namespace {

int run(int argc, char** argv) {
  CLI::App app{
      "roadcast-autoware-input: reads Autoware's tracked objects (autoware_perception_msgs/msg/TrackedObjects, default DDS "
      "topic rt/perception/object_recognition/tracking/objects, the ROS 2 topic "
      "/perception/object_recognition/tracking/objects) and publishes each message as the next rc/agents frame of one "
      "source. A message in another frame than the map frame is refused and counted (RoadCast runs no TF)."};
  dds::ServiceCommandLine<config::AutowareInputConfig> cli(app, "roadcast-autoware-input",
                                                           "AutowareInputConfig (proto/autoware_input_config.proto)");
  CLI11_PARSE(app, argc, argv);

  return runtime::exit_code_of([&] {
    const config::AutowareInputConfig config = cli.start();
    runtime::check_foreign_topic(config.tracker().topic(), "tracker.topic", cli.config_origin());
    runtime::check_source_id(config.tracker().source_id(), config.sources().max_source_id_length(), "tracker.source_id",
                             cli.config_origin());
    const dds::CommonOptions& common = cli.common();
    runtime::ServiceCounters counters;
    steps::TrackerInputStep step(config, counters);

    dds::DdsParticipant participant = common.participant(cli.naming(config));
    dds::Reader<::autoware_perception_msgs::msg::TrackedObjects, ::autoware_perception_msgs::msg::TrackedObjectsPubSubType> input(
        participant, config.tracker().topic());
    dds::Writer<::roadcast_msgs::msg::AgentFrame, ::roadcast_msgs::msg::AgentFramePubSubType> output(participant, core::kAgentsTopic);
    dds::StatusPublisher status(participant, "roadcast-autoware-input", config.instance(), "autoware-tracked-objects", counters,
                                config.status_period_s());
    spdlog::info("roadcast-autoware-input on domain {} ({}): {} to {} as source '{}' (map frame {})", common.domain, common.profile_path(),
                 config.tracker().topic(), core::kAgentsTopic, config.tracker().source_id(), config.map_frame());
    dds::serve_step(input, output, step, status, counters, config.sources(), dds::LetGo::kCountAsDropped);
    spdlog::info("roadcast-autoware-input stopped");
    return 0;
  });
}

}  // namespace
}  // namespace roadcast

int main(int argc, char** argv) { return roadcast::run(argc, argv); }

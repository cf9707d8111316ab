// roadcast-graph: rc/agents in, rc/graph out. Per source: validation, the DGG, its canonical and
// aligned spectrum, accumulated degrees (graph::GraphStage). rc/status once a period.
#include <spdlog/spdlog.h>

#include "dds/program_options.h"
#include "dds/service_command_line.h"
#include "dds/service_loop.h"
#include "roadcast_dds/roadcastPubSubTypes.h"
#include "runtime/program_setup.h"
#include "steps/graph_step.h"

namespace roadcast {
namespace {

int run(int argc, char** argv) {
  CLI::App app{
      "roadcast-graph: builds the traffic graph (DGG), its spectrum and the accumulated degrees of "
      "every frame on rc/agents, per source, and publishes them on rc/graph. Invalid input is "
      "refused, counted on rc/status and logged; the service goes on."};
  dds::ServiceCommandLine<config::GraphServiceConfig> cli(app, "roadcast-graph", "GraphServiceConfig (proto/graph_service_config.proto)");
  CLI11_PARSE(app, argc, argv);

  return runtime::exit_code_of([&] {
    const config::GraphServiceConfig config = cli.start();
    const dds::CommonOptions& common = cli.common();
    runtime::ServiceCounters counters;
    steps::GraphStep step(config, counters);

    dds::DdsParticipant participant = common.participant(cli.naming(config));
    dds::Reader<::roadcast_msgs::msg::AgentFrame, ::roadcast_msgs::msg::AgentFramePubSubType> input(participant, core::kAgentsTopic);
    dds::Writer<::roadcast_msgs::msg::TrafficGraph, ::roadcast_msgs::msg::TrafficGraphPubSubType> output(participant, core::kGraphTopic);
    dds::StatusPublisher status(participant, "roadcast-graph", config.instance(), graph::GraphStage::kMethod, counters,
                                config.status_period_s());
    spdlog::info("roadcast-graph on domain {} ({}), mu {} m, k {}", common.domain, common.profile_path(), config.graph().mu_m(),
                 config.spectrum().k());
    dds::serve_step(input, output, step, status, counters, config.sources());
    spdlog::info("roadcast-graph stopped");
    return 0;
  });
}

}  // namespace
}  // namespace roadcast

int main(int argc, char** argv) { return roadcast::run(argc, argv); }

// roadcast-graph: rc/agents in, rc/graph out. Per source: validation, the DGG, its canonical and
// aligned spectrum, accumulated degrees (graph::GraphStage). rc/status once a period.
#include <chrono>

#include <spdlog/spdlog.h>

#include "core/stop_signal.h"
#include "core/text_proto.h"
#include "dds/agent_frame_conversion.h"
#include "dds/graph_conversion.h"
#include "dds/participant.h"
#include "dds/program_options.h"
#include "dds/status_publisher.h"
#include "dds/topics.h"
#include "graph/graph_stage.h"
#include "roadcast_dds/roadcastPubSubTypes.h"

namespace roadcast {
namespace {

int run(int argc, char** argv) {
  CLI::App app{"roadcast-graph: builds the traffic graph (DGG), its spectrum and the accumulated degrees of "
               "every frame on rc/agents, per source, and publishes them on rc/graph. Invalid input is "
               "refused, counted on rc/status and logged; the service goes on."};
  dds::CommonOptions common;
  std::string config_path;
  dds::add_common_options(app, common);
  app.add_option("--config", config_path, "GraphServiceConfig in protobuf text format (idl/graph_service_config.proto)")
      ->check(CLI::ExistingFile);
  CLI11_PARSE(app, argc, argv);
  dds::setup_logging("roadcast-graph", common);
  core::install_stop_signal_handlers();

  return dds::exit_code_of([&] {
    config::GraphServiceConfig config;
    if (!config_path.empty()) core::load_text_proto(config_path, config);
    graph::GraphStage stage(config);
    core::ServiceCounters counters;

    dds::DdsParticipant participant(common.domain, common.profile_path());
    dds::Reader<::roadcast::AgentFrame, ::roadcast::AgentFramePubSubType> agents(participant, dds::kAgentsTopic,
                                                                                dds::data_reader_qos());
    dds::Writer<::roadcast::TrafficGraph, ::roadcast::TrafficGraphPubSubType> graphs(participant, dds::kGraphTopic,
                                                                                    dds::data_writer_qos());
    const dds::ServiceIdentity identity{"roadcast-graph",
                                        config.instance().empty() ? dds::default_instance_name() : config.instance(),
                                        graph::GraphStage::kMethod};
    dds::StatusPublisher status(participant, identity, counters,
                                std::chrono::milliseconds(static_cast<int>(config.status_period_s() * 1000)));
    status.publish(::roadcast::STARTING);
    spdlog::info("roadcast-graph on domain {} ({}), mu {} m, k {}", common.domain, common.profile_path(),
                 config.graph().mu_m(), config.spectrum().k());

    ::roadcast::AgentFrame sample;
    std::uint64_t refusals_logged = 0;
    while (!core::stop_requested()) {
      agents.wait(std::chrono::milliseconds(100));
      while (!core::stop_requested() && agents.take(sample)) {
        counters.frame_in();
        const auto start = std::chrono::steady_clock::now();
        core::Frame frame = dds::to_core_frame(sample);
        const graph::GraphStageResult r = stage.process(sample.source_id(), frame);
        for (const core::Rejection& rej : r.validation.rejections) {
          counters.rejected(rej.reason);
          // Rate-limited: the first ten, then every thousandth.
          if (refusals_logged < 10 || refusals_logged % 1000 == 0) {
            spdlog::warn("source '{}' frame {}: refused {}: {} ({})", sample.source_id().substr(0, 64),
                         sample.sequence_number(), rej.agent ? "agent " + std::to_string(*rej.agent) : "the frame",
                         core::reject_reason_name(rej.reason), rej.detail);
          }
          ++refusals_logged;
        }
        if (r.missed_frames > 0) counters.dropped(r.missed_frames);
        if (!r.graph) continue;
        ::roadcast::TrafficGraph out = dds::to_graph_message(sample.source_id(), frame, *r.graph, *r.degrees);
        graphs.write(out);
        counters.frame_out(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
      }
      status.tick();
    }
    status.publish(::roadcast::STOPPING);
    spdlog::info("roadcast-graph stopping");
    return 0;
  });
}

}  // namespace
}  // namespace roadcast

int main(int argc, char** argv) { return roadcast::run(argc, argv); }

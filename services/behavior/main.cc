// roadcast-behavior: rc/spectrum_forecast in, rc/behavior out: the paper's rule on each agent's
// forecast theta' (behavior::label_agents).
#include <spdlog/spdlog.h>

#include "core/program_setup.h"
#include "behavior/behavior_stage.h"
#include "dds/forecast_conversion.h"
#include "dds/program_options.h"
#include "dds/service_command_line.h"
#include "dds/service_loop.h"
#include "dds/topics.h"
#include "roadcast_dds/roadcastPubSubTypes.h"

namespace roadcast {
namespace {

int run(int argc, char** argv) {
  CLI::App app{"roadcast-behavior: labels every agent OVERSPEEDING, NEUTRAL or UNDERSPEEDING from its forecast "
               "theta' on rc/spectrum_forecast and publishes rc/behavior."};
  dds::ServiceCommandLine<config::BehaviorServiceConfig> cli(app, "roadcast-behavior", "BehaviorServiceConfig (idl/forecast_service_config.proto)");
  CLI11_PARSE(app, argc, argv);

  return core::exit_code_of([&] {
    const config::BehaviorServiceConfig config = cli.start();
    const dds::CommonOptions& common = cli.common();
    core::ServiceCounters counters;
    dds::RefusalLog refusals(counters);
    dds::EventLog events(counters);
    behavior::BehaviorStage stage(config, events.sink());
    const std::string& method = stage.method();

    dds::DdsParticipant participant(common.domain, common.profile_path());
    dds::Reader<::roadcast::SpectrumForecast, ::roadcast::SpectrumForecastPubSubType> input(
        participant, dds::kSpectrumForecastTopic, dds::data_reader_qos());
    dds::Writer<::roadcast::BehaviorForecast, ::roadcast::BehaviorForecastPubSubType> output(participant, dds::kBehaviorTopic,
                                                                                            dds::data_writer_qos(config.health()));
    dds::StatusPublisher status(participant, "roadcast-behavior", config.instance(), method, counters,
                                config.status_period_s(), config.health());
    spdlog::info("roadcast-behavior on domain {} ({}), lambda1 {}, lambda2 {}, method {}", common.domain,
                 common.profile_path(), stage.thresholds().lambda1, stage.thresholds().lambda2, method);
    dds::serve<::roadcast::SpectrumForecast>(input, status, counters, config.sources(), [&](::roadcast::SpectrumForecast& sample) {
      std::string error;
      const auto rates = dds::forecast_theta_rates(sample, error);
      if (!rates) {
        refusals.record(sample.source_id(), sample.sequence_number(), core::RejectReason::kMalformedSample, error);
        stage.note_refused(sample.source_id(), sample.sequence_number());
        return false;
      }
      const auto r = stage.process(sample.source_id(), sample.stamp_ns(), sample.sequence_number(), sample.agent_ids(), *rates);
      if (r.missed_frames > 0) counters.dropped(r.missed_frames);
      if (r.refused) {
        refusals.record(sample.source_id(), sample.sequence_number(), *r.refused, "the sample: " + r.detail);
        return false;
      }
      ::roadcast::BehaviorForecast out = dds::to_behavior_message(sample, method, r.labels);
      if (!output.write(out)) counters.event(core::ServiceEvent::kWriteFailed);
      return true;
    }, [&] {
      stage.evict_idle();
      counters.set_state_size(stage.sources(), 0);
    });
    spdlog::info("roadcast-behavior stopped");
    return 0;
  });
}

}  // namespace
}  // namespace roadcast

int main(int argc, char** argv) { return roadcast::run(argc, argv); }

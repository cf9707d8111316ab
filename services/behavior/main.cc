// roadcast-behavior: rc/spectrum_forecast in, rc/behavior out: the paper's rule on each agent's
// forecast theta' (behavior::label_agents).
#include <spdlog/spdlog.h>

#include "core/program_setup.h"
#include "dds/program_options.h"
#include "dds/service_command_line.h"
#include "dds/service_loop.h"
#include "dds/service_steps.h"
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
    dds::BehaviorStep step(config, counters);
    const behavior::BehaviorStage& stage = step.stage();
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
    ::roadcast::BehaviorForecast out;
    dds::serve<::roadcast::SpectrumForecast>(input, status, counters, config.sources(), [&](::roadcast::SpectrumForecast& sample) {
      if (!step.process(sample, out)) return false;
      if (!output.write(out)) counters.event(core::ServiceEvent::kWriteFailed);
      return true;
    }, [&] { step.housekeeping(); });
    spdlog::info("roadcast-behavior stopped");
    return 0;
  });
}

}  // namespace
}  // namespace roadcast

int main(int argc, char** argv) { return roadcast::run(argc, argv); }

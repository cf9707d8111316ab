// roadcast-trajectory: rc/agents in, rc/trajectory_forecast out: per source, every agent seen
// long enough gets a forecast of its next positions with uncertainty (forecast::TrajectoryStage
// with the predictor of the config: the stream 1 model, or the constant-velocity baseline, named
// on every forecast and on rc/status).
#include <spdlog/spdlog.h>

#include "dds/program_options.h"
#include "dds/service_command_line.h"
#include "dds/service_loop.h"
#include "inference/trajectory_predictor_factory.h"
#include "roadcast_dds/roadcastPubSubTypes.h"
#include "runtime/program_setup.h"
#include "steps/trajectory_step.h"

namespace roadcast {
namespace {

int run(int argc, char** argv) {
  CLI::App app{
      "roadcast-trajectory: forecasts every agent's trajectory (modes with probabilities, each a bivariate "
      "Gaussian per future step) from rc/agents and publishes rc/trajectory_forecast."};
  dds::ServiceCommandLine<config::TrajectoryServiceConfig> cli(app, "roadcast-trajectory",
                                                               "TrajectoryServiceConfig (proto/forecast_service_config.proto)");
  CLI11_PARSE(app, argc, argv);

  return runtime::exit_code_of([&] {
    const config::TrajectoryServiceConfig config = cli.start();
    const dds::CommonOptions& common = cli.common();
    runtime::ServiceCounters counters;
    steps::TrajectoryStep step(config, inference::make_trajectory_predictor(config, cli.config_dir()), counters);
    const forecast::TrajectoryStage& stage = step.stage();

    dds::DdsParticipant participant = common.participant(cli.naming(config));
    dds::Reader<::roadcast_msgs::msg::AgentFrame, ::roadcast_msgs::msg::AgentFramePubSubType> input(participant, core::kAgentsTopic);
    dds::Writer<::roadcast_msgs::msg::TrajectoryForecast, ::roadcast_msgs::msg::TrajectoryForecastPubSubType> output(
        participant, core::kTrajectoryForecastTopic);
    const std::string& method = step.method();
    dds::StatusPublisher status(participant, "roadcast-trajectory", config.instance(), method, counters, config.status_period_s());
    spdlog::info("roadcast-trajectory on domain {} ({}), {} steps of {} s, method {}, shard {} of {}", common.domain, common.profile_path(),
                 config.horizon_steps(), config.step_s(), method, stage.shard().index(), stage.shard().count());
    dds::serve_step(input, output, step, status, counters, config.sources());
    spdlog::info("roadcast-trajectory stopped");
    return 0;
  });
}

}  // namespace
}  // namespace roadcast

int main(int argc, char** argv) { return roadcast::run(argc, argv); }

// roadcast-spectral: rc/graph in, rc/spectrum_forecast out: stream 2, the spectra (and theta') of
// the next steps per source (forecast::SpectralStage with the config's predictor: the stream 2
// model, or the persistence baseline, named on rc/status).
#include <spdlog/spdlog.h>

#include "dds/program_options.h"
#include "dds/service_command_line.h"
#include "dds/service_loop.h"
#include "inference/spectrum_predictor_factory.h"
#include "roadcast_dds/roadcastPubSubTypes.h"
#include "runtime/program_setup.h"
#include "steps/spectral_step.h"

namespace roadcast {
namespace {

int run(int argc, char** argv) {
  CLI::App app{
      "roadcast-spectral: forecasts each source's graph spectra and theta' over the next steps from "
      "rc/graph and publishes rc/spectrum_forecast."};
  dds::ServiceCommandLine<config::SpectralServiceConfig> cli(app, "roadcast-spectral",
                                                             "SpectralServiceConfig (proto/forecast_service_config.proto)");
  CLI11_PARSE(app, argc, argv);

  return runtime::exit_code_of([&] {
    const config::SpectralServiceConfig config = cli.start();
    const dds::CommonOptions& common = cli.common();
    runtime::ServiceCounters counters;
    steps::SpectralStep step(config, inference::make_spectrum_predictor(config, cli.config_dir()), counters);

    dds::DdsParticipant participant = common.participant(cli.naming(config));
    dds::Reader<::roadcast_msgs::msg::TrafficGraph, ::roadcast_msgs::msg::TrafficGraphPubSubType> input(participant, core::kGraphTopic);
    dds::Writer<::roadcast_msgs::msg::SpectrumForecast, ::roadcast_msgs::msg::SpectrumForecastPubSubType> output(
        participant, core::kSpectrumForecastTopic);
    const std::string& method = step.method();
    dds::StatusPublisher status(participant, "roadcast-spectral", config.instance(), method, counters, config.status_period_s());
    spdlog::info("roadcast-spectral on domain {} ({}), {} steps, method {}", common.domain, common.profile_path(), config.horizon_steps(),
                 method);
    dds::serve_step(input, output, step, status, counters, config.sources());
    spdlog::info("roadcast-spectral stopped");
    return 0;
  });
}

}  // namespace
}  // namespace roadcast

int main(int argc, char** argv) { return roadcast::run(argc, argv); }

// roadcast-behavior: rc/behavior out, every agent labelled OVERSPEEDING, NEUTRAL or UNDERSPEEDING
// by the config's method: the learned classifier on rc/agents (inference::LearnedBehaviorStage,
// the default), or the paper's rule on each agent's forecast theta' of rc/spectrum_forecast
// (behavior::label_agents).
#include <spdlog/spdlog.h>

#include "dds/program_options.h"
#include "dds/service_command_line.h"
#include "dds/service_loop.h"
#include "inference/behavior_model_loading.h"
#include "roadcast_dds/roadcastPubSubTypes.h"
#include "runtime/program_setup.h"
#include "steps/learned_behavior_step.h"
#include "steps/theta_rule_step.h"

namespace roadcast {
namespace {

using Output = dds::Writer<::roadcast_msgs::msg::BehaviorForecast, ::roadcast_msgs::msg::BehaviorForecastPubSubType>;

// Reads `topic`, labels each sample with `step` and publishes what it gives, until stopped.
template <typename Sample, typename SampleType, typename Step>
void serve_with(Step& step, const char* topic, dds::DdsParticipant& participant, Output& output, dds::StatusPublisher& status,
                runtime::ServiceCounters& counters, const config::BehaviorServiceConfig& config) {
  dds::Reader<Sample, SampleType> input(participant, topic);
  dds::serve_step(input, output, step, status, counters, config.sources());
}

int run(int argc, char** argv) {
  CLI::App app{
      "roadcast-behavior: labels every agent OVERSPEEDING, NEUTRAL or UNDERSPEEDING and publishes rc/behavior: "
      "by default with the learned classifier on rc/agents (the driving of each agent's observed window against "
      "the traffic around it), or with method THETA_RULE by the paper's rule on the forecast theta' of "
      "rc/spectrum_forecast."};
  dds::ServiceCommandLine<config::BehaviorServiceConfig> cli(app, "roadcast-behavior",
                                                             "BehaviorServiceConfig (proto/forecast_service_config.proto)");
  CLI11_PARSE(app, argc, argv);

  return runtime::exit_code_of([&] {
    const config::BehaviorServiceConfig config = cli.start();
    const dds::CommonOptions& common = cli.common();
    runtime::ServiceCounters counters;
    const bool learned = config.method() == config::BehaviorServiceConfig::LEARNED;
    // Loaded before joining the domain: a missing or foreign model stops the service here.
    std::optional<steps::LearnedBehaviorStep> learned_step;
    std::optional<steps::ThetaRuleStep> rule_step;
    std::string method, input_topic;
    if (learned) {
      inference::LoadedBehaviorModel loaded = inference::load_behavior_model(config, cli.config_dir());
      spdlog::info("behavior model {} ({}): {} observed steps of {} s", loaded.path, loaded.model_id, loaded.model.observed_steps(),
                   loaded.model.step_s());
      learned_step.emplace(config, std::move(loaded.model), loaded.model_id, counters);
      method = learned_step->stage().method();
      input_topic = core::kAgentsTopic;
    } else {
      rule_step.emplace(config, counters);
      method = rule_step->stage().method();
      input_topic = core::kSpectrumForecastTopic;
      spdlog::info("theta' rule: lambda1 {}, lambda2 {}", rule_step->stage().thresholds().lambda1, rule_step->stage().thresholds().lambda2);
    }

    dds::DdsParticipant participant = common.participant(cli.naming(config));
    Output output(participant, core::kBehaviorTopic);
    dds::StatusPublisher status(participant, "roadcast-behavior", config.instance(), method, counters, config.status_period_s());
    spdlog::info("roadcast-behavior on domain {} ({}), method {}, reading {}", common.domain, common.profile_path(), method, input_topic);
    if (learned) {
      serve_with<::roadcast_msgs::msg::AgentFrame, ::roadcast_msgs::msg::AgentFramePubSubType>(
          *learned_step, core::kAgentsTopic, participant, output, status, counters, config);
    } else {
      serve_with<::roadcast_msgs::msg::SpectrumForecast, ::roadcast_msgs::msg::SpectrumForecastPubSubType>(
          *rule_step, core::kSpectrumForecastTopic, participant, output, status, counters, config);
    }
    spdlog::info("roadcast-behavior stopped");
    return 0;
  });
}

}  // namespace
}  // namespace roadcast

int main(int argc, char** argv) { return roadcast::run(argc, argv); }

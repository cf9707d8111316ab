#include "steps/theta_rule_step.h"

#include "steps/behavior_conversion.h"
#include "steps/spectrum_conversion.h"

namespace roadcast::steps {

ThetaRuleStep::ThetaRuleStep(const config::BehaviorServiceConfig& config, runtime::ServiceCounters& counters, core::ReceiverClock clock)
    : logs_(counters), stage_(config, logs_.events.sink(), std::move(clock)) {}

bool ThetaRuleStep::process(const ::roadcast_msgs::msg::SpectrumForecast& sample, ::roadcast_msgs::msg::BehaviorForecast& out) {
  const auto rates = forecast_theta_rates(sample);
  if (!rates) {
    logs_.refusals.record(sample.source_id(), sample.sequence_number(), core::RejectReason::kMalformedSample, rates.error());
    stage_.note_refused(sample.source_id(), sample.sequence_number());
    return false;
  }
  const auto r = stage_.process(sample.source_id(), sample.stamp_ns(), sample.sequence_number(), sample.agent_ids(), *rates);
  logs_.record(sample.source_id(), sample.sequence_number(), r);
  if (!r.output) return false;
  out = to_behavior_message(sample, stage_.method(), *r.output);
  return true;
}

void ThetaRuleStep::housekeeping() {
  stage_.evict_idle();
  logs_.counters.set_state_size(stage_.sources(), 0);
}

}  // namespace roadcast::steps

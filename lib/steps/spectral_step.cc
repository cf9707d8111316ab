#include "steps/spectral_step.h"

#include "steps/spectrum_conversion.h"

namespace roadcast::steps {

SpectralStep::SpectralStep(const config::SpectralServiceConfig& config, std::unique_ptr<forecast::SpectrumPredictor> predictor,
                           runtime::ServiceCounters& counters, core::ReceiverClock clock)
    : logs_(counters),
      variant_(config.variant()),
      stage_(config, std::move(predictor), logs_.events.sink(), std::move(clock)),
      method_(stage_.predictor().method()) {}

bool SpectralStep::process(const ::roadcast_msgs::msg::TrafficGraph& sample, ::roadcast_msgs::msg::SpectrumForecast& out) {
  auto observation = to_spectrum_observation(sample, variant_);
  if (!observation) {
    logs_.refusals.record(sample.source_id(), sample.sequence_number(), core::RejectReason::kMalformedSample, observation.error());
    stage_.note_refused(sample.source_id(), sample.sequence_number());
    return false;
  }
  const forecast::SpectralStageResult r = stage_.process(sample.source_id(), std::move(*observation));
  logs_.record(sample.source_id(), sample.sequence_number(), r);
  if (!r.output) return false;
  out = to_spectrum_forecast_message(sample.source_id(), method_, *r.output);
  return true;
}

void SpectralStep::housekeeping() {
  stage_.evict_idle();
  logs_.counters.set_state_size(stage_.sources(), stage_.tracked_agents());
}

}  // namespace roadcast::steps

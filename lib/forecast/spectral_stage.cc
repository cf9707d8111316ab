#include "forecast/spectral_stage.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/stamp.h"
#include "core/thinned_history.h"

namespace roadcast::forecast {

SpectralStage::SpectralStage(const config::SpectralServiceConfig& config, std::unique_ptr<SpectrumPredictor> predictor,
                             core::ServiceEventSink events, core::ReceiverClock clock)
    : limits_{config.max_agents(),
              config.k(),
              config.max_forecast_mb(),
              config.horizon_steps(),
              core::seconds_to_ns(config.step_s()),
              core::seconds_to_ns(config.history_s()),
              core::seconds_to_ns(config.max_gap_s())},
      predictor_(std::move(predictor)),
      sources_(
          config.sources(), [] { return std::deque<SpectrumObservation>(); }, std::move(events), std::move(clock)) {}

bool SpectralStage::check(const SpectrumObservation& observation, core::ValidationResult& validation) const {
  const std::size_t agents = observation.ids.size();
  const auto k = static_cast<std::size_t>(observation.embedding.cols());
  const double forecast_mb = static_cast<double>(agents) * limits_.horizon_steps * static_cast<double>(k + 1) * sizeof(double) * 1e-6;
  if (agents > limits_.max_agents) {
    validation.refuse(core::RejectReason::kTooManyAgents, fmt::format("{} agents, limit {}", agents, limits_.max_agents));
  } else if (k != limits_.k) {
    validation.refuse(core::RejectReason::kMalformedSample,
                      fmt::format("k {}, this service's k {} (the graph service's GraphConfig.k)", k, limits_.k));
  } else if (forecast_mb > limits_.max_forecast_mb) {
    validation.refuse(core::RejectReason::kTooManyAgents,
                      fmt::format("its forecast of {} agents would be {:.1f} MB, limit {} MB (max_forecast_mb)", agents, forecast_mb,
                                  limits_.max_forecast_mb));
  }
  return validation.frame_accepted;
}

std::size_t SpectralStage::agents_of(const std::deque<SpectrumObservation>& history) {
  return history.empty() ? 0 : history.back().ids.size();
}

SpectralStageResult SpectralStage::process(const std::string& source_id, SpectrumObservation observation) {
  return sources_.run<SpectrumForecast>(
      source_id, observation.stamp_ns, observation.sequence,
      [&](core::ValidationResult& validation) { return check(observation, validation); },
      [&](std::deque<SpectrumObservation>& history, SpectralStageResult& r) {
        if (!history.empty() && core::stamp_diff_ns(observation.stamp_ns, history.back().stamp_ns) > limits_.max_gap_ns) history.clear();
        core::append_thinned(history, std::move(observation), limits_.history_ns, limits_.step_ns / 2,
                             [](const SpectrumObservation& o) { return o.stamp_ns; });
        r.output = predictor_->predict(history, limits_.horizon_steps, limits_.step_ns);
      },
      agents_of);
}

std::size_t SpectralStage::tracked_agents() const { return sources_.agents(agents_of); }

}  // namespace roadcast::forecast

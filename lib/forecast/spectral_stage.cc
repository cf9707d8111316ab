#include "forecast/spectral_stage.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "core/stamp.h"
#include "core/thinned_history.h"

namespace roadcast::forecast {

SpectralStage::SpectralStage(const config::SpectralServiceConfig& config, std::unique_ptr<SpectrumPredictor> predictor,
                             core::ServiceEventSink events, core::ReceiverClock clock)
    : config_(config),
      step_ns_(core::seconds_to_ns(config.step_s())),
      history_ns_(core::seconds_to_ns(config.history_s())),
      max_gap_ns_(core::seconds_to_ns(config.max_gap_s())),
      predictor_(std::move(predictor)),
      sources_(
          config.sources(), [] { return std::deque<SpectrumObservation>(); }, std::move(events), std::move(clock)) {}

SpectralStageResult SpectralStage::check(const SpectrumObservation& observation) const {
  SpectralStageResult r;
  const std::size_t agents = observation.ids.size();
  const auto k = static_cast<std::size_t>(observation.embedding.cols());
  const double forecast_mb = static_cast<double>(agents) * config_.horizon_steps() * static_cast<double>(k + 1) * sizeof(double) * 1e-6;
  if (agents > config_.max_agents()) {
    r.refused = core::RejectReason::kTooManyAgents;
    r.detail = fmt::format("{} agents, limit {}", agents, config_.max_agents());
  } else if (k != config_.k()) {
    r.refused = core::RejectReason::kMalformedSample;
    r.detail = fmt::format("k {}, this service's k {} (the graph service's GraphConfig.k)", k, config_.k());
  } else if (forecast_mb > config_.max_forecast_mb()) {
    r.refused = core::RejectReason::kTooManyAgents;
    r.detail = fmt::format("its forecast of {} agents would be {:.1f} MB, limit {} MB (max_forecast_mb)", agents, forecast_mb,
                           config_.max_forecast_mb());
  }
  return r;
}

std::size_t SpectralStage::agents_of(const std::deque<SpectrumObservation>& history) {
  return history.empty() ? 0 : history.back().ids.size();
}

SpectralStageResult SpectralStage::process(const std::string& source_id, SpectrumObservation observation) {
  SpectralStageResult r = check(observation);
  const bool legal = !r.refused;
  const auto admitted = sources_.admit(source_id, observation.stamp_ns, observation.sequence, [&] { return legal; });
  r.missed_frames = admitted.missed_frames;
  if (admitted.refused) {
    r.refused = admitted.refused;
    r.detail = admitted.detail;
    return r;
  }
  if (admitted.state == nullptr) return r;  // refused by check()
  std::deque<SpectrumObservation>& history = *admitted.state;
  const auto error = sources_.run_guarded(source_id, [&] {
    if (!history.empty() && core::stamp_diff_ns(observation.stamp_ns, history.back().stamp_ns) > max_gap_ns_) history.clear();
    core::append_thinned(history, std::move(observation), history_ns_, step_ns_ / 2,
                         [](const SpectrumObservation& o) { return o.stamp_ns; });
    r.forecast = predictor_->predict(history, config_.horizon_steps(), step_ns_);
  });
  if (error) {
    r.forecast.reset();
    r.refused = core::RejectReason::kInternalError;
    r.detail = *error;
    return r;
  }
  sources_.enforce_agent_budget(source_id, agents_of);
  return r;
}

std::size_t SpectralStage::tracked_agents() const {
  std::size_t n = 0;
  sources_.for_each([&](const std::string&, const std::deque<SpectrumObservation>& h) { n += agents_of(h); });
  return n;
}

}  // namespace roadcast::forecast

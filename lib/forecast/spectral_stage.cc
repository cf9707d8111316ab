#include "forecast/spectral_stage.h"

#include <algorithm>
#include <cmath>

namespace roadcast::forecast {

SpectralStage::SpectralStage(const config::SpectralServiceConfig& config, std::unique_ptr<SpectrumPredictor> predictor,
                             core::ServiceEventSink events, core::ReceiverClock clock)
    : config_(config),
      predictor_(std::move(predictor)),
      sources_(config.sources(), [] { return std::deque<SpectrumObservation>(); }, std::move(events), std::move(clock)) {}

SpectralStageResult SpectralStage::process(const std::string& source_id, SpectrumObservation observation) {
  SpectralStageResult r;
  const std::size_t agents = observation.ids.size();
  const auto admitted = sources_.admit(source_id, observation.stamp_ns, observation.sequence,
                                       [&] { return agents <= config_.max_agents(); });
  r.missed_frames = admitted.missed_frames;
  if (admitted.refused) {
    r.refused = admitted.refused;
    r.detail = admitted.detail;
    return r;
  }
  if (admitted.state == nullptr) {
    r.refused = core::RejectReason::kTooManyAgents;
    r.detail = std::to_string(agents) + " agents, limit " + std::to_string(config_.max_agents());
    return r;
  }
  std::deque<SpectrumObservation>& history = *admitted.state;
  const auto error = sources_.run_guarded(source_id, [&] {
    history.push_back(std::move(observation));
    if (history.size() > static_cast<std::size_t>(config_.history_steps())) history.pop_front();
    r.forecast = predictor_->predict(history, config_.horizon_steps(), std::llround(config_.step_s() * 1e9));
  });
  if (error) {
    r.forecast.reset();
    r.refused = core::RejectReason::kInternalError;
    r.detail = *error;
  }
  return r;
}

std::size_t SpectralStage::tracked_agents() const {
  std::size_t n = 0;
  sources_.for_each([&](const std::string&, const std::deque<SpectrumObservation>& h) {
    if (!h.empty()) n += h.back().ids.size();
  });
  return n;
}

}  // namespace roadcast::forecast

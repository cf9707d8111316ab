#include "forecast/spectral_stage.h"

#include <algorithm>
#include <cmath>

namespace roadcast::forecast {

SpectralStage::SpectralStage(const config::SpectralServiceConfig& config, std::unique_ptr<SpectrumPredictor> predictor)
    : config_(config), predictor_(std::move(predictor)), order_(config.max_sources()) {}

SpectralStageResult SpectralStage::process(const std::string& source_id, SpectrumObservation observation) {
  SpectralStageResult r;
  const auto admitted = order_.admit(source_id, observation.stamp_ns, observation.sequence);
  r.refused = admitted.refused;
  r.missed_frames = admitted.missed_frames;
  if (r.refused) return r;
  std::deque<SpectrumObservation>& history = history_[source_id];
  history.push_back(std::move(observation));
  if (history.size() > static_cast<std::size_t>(std::max(config_.history_steps(), 1))) history.pop_front();
  r.forecast = predictor_->predict(history, config_.horizon_steps(), std::llround(config_.step_s() * 1e9));
  return r;
}

}  // namespace roadcast::forecast

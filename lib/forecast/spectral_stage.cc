#include "forecast/spectral_stage.h"

#include <cmath>

namespace roadcast::forecast {

SpectralStage::SpectralStage(const config::SpectralServiceConfig& config, std::unique_ptr<SpectrumPredictor> predictor)
    : config_(config), predictor_(std::move(predictor)) {}

SpectralStageResult SpectralStage::process(const std::string& source_id, SpectrumObservation observation) {
  SpectralStageResult r;
  auto it = sources_.find(source_id);
  if (it == sources_.end()) {
    if (sources_.size() >= config_.max_sources()) {
      r.refused = core::RejectReason::kTooManySources;
      return r;
    }
    it = sources_.emplace(source_id, std::deque<SpectrumObservation>{}).first;
  }
  std::deque<SpectrumObservation>& history = it->second;
  if (!history.empty()) {
    if (observation.stamp_ns <= history.back().stamp_ns) {
      r.refused = core::RejectReason::kStampNotIncreasing;
      return r;
    }
    if (observation.sequence > history.back().sequence + 1) r.missed_frames = observation.sequence - history.back().sequence - 1;
  }
  history.push_back(std::move(observation));
  if (history.size() > kHistory) history.pop_front();
  r.forecast = predictor_->predict(history, config_.horizon_steps(), std::llround(config_.step_s() * 1e9));
  return r;
}

}  // namespace roadcast::forecast

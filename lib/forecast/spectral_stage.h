// The spectral stage as roadcast-spectral runs it: per source, the recent spectrum observations
// and a forecast of the next steps from the configured predictor. Ordering per source and the
// source limit: core::SourceOrder.
#pragma once

#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "core/rejection.h"
#include "core/source_order.h"
#include "forecast/spectrum_predictor.h"
#include "forecast_service_config.pb.h"

namespace roadcast::forecast {

struct SpectralStageResult {
  std::optional<core::RejectReason> refused;
  std::uint64_t missed_frames = 0;
  std::optional<SpectrumForecast> forecast;
};

class SpectralStage {
 public:
  SpectralStage(const config::SpectralServiceConfig& config, std::unique_ptr<SpectrumPredictor> predictor);
  SpectralStageResult process(const std::string& source_id, SpectrumObservation observation);
  const SpectrumPredictor& predictor() const { return *predictor_; }

 private:
  config::SpectralServiceConfig config_;
  std::unique_ptr<SpectrumPredictor> predictor_;
  core::SourceOrder order_;
  std::map<std::string, std::deque<SpectrumObservation>> history_;
};

}  // namespace roadcast::forecast

// The spectral stage as roadcast-spectral runs it: per source (core::SourceTable: order, resets,
// evictions), the observations of the last history_s (at least step_s / 2 apart, the newest always
// kept; a gap over max_gap_s starts afresh) and a forecast of the next steps from the configured
// predictor. A sample of more than max_agents agents, or whose forecast would pass
// max_forecast_mb, is refused (too_many_agents), and so is one of another k than the config's
// (malformed_sample), before its source's state is touched; one whose forecast throws is refused
// (internal_error) and its source reset.
#pragma once

#include <deque>
#include <memory>
#include <optional>
#include <string>

#include "core/source_table.h"
#include "core/stage_result.h"
#include "forecast/spectrum_predictor.h"
#include "forecast_service_config.pb.h"

namespace roadcast::forecast {

using SpectralStageResult = core::StageResult<SpectrumForecast>;

class SpectralStage {
 public:
  SpectralStage(const config::SpectralServiceConfig& config, std::unique_ptr<SpectrumPredictor> predictor,
                core::ServiceEventSink events = {}, core::ReceiverClock clock = core::steady_now_ns);
  SpectralStageResult process(const std::string& source_id, SpectrumObservation observation);
  // A sample that did not convert (malformed_sample): not counted again as missed.
  void note_refused(const std::string& source_id, std::uint64_t sequence) { sources_.note_refused(source_id, sequence); }
  void evict_idle() { sources_.evict_idle(); }
  std::size_t sources() const { return sources_.size(); }
  std::size_t tracked_agents() const;
  // The agents a source's state holds: those of its newest spectrum.
  static std::size_t agents_of(const std::deque<SpectrumObservation>& history);
  const SpectrumPredictor& predictor() const { return *predictor_; }

 private:
  // What a sample is checked against, and the forecast asked of the predictor.
  struct Limits {
    std::size_t max_agents = 0;
    std::size_t k = 0;
    double max_forecast_mb = 0.0;
    int horizon_steps = 0;
    std::int64_t step_ns = 0, history_ns = 0, max_gap_ns = 0;
  };
  // False, with the refusal in `validation`, for a sample over its size limits or of another k.
  bool check(const SpectrumObservation& observation, core::ValidationResult& validation) const;

  Limits limits_;
  std::unique_ptr<SpectrumPredictor> predictor_;
  core::SourceTable<std::deque<SpectrumObservation>> sources_;
};

}  // namespace roadcast::forecast

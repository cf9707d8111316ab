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

#include "core/rejection.h"
#include "core/source_table.h"
#include "forecast/spectrum_predictor.h"
#include "forecast_service_config.pb.h"

namespace roadcast::forecast {

struct SpectralStageResult {
  std::optional<core::RejectReason> refused;
  std::string detail;  // why, when refused
  std::uint64_t missed_frames = 0;
  std::optional<SpectrumForecast> forecast;
};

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
  // The sample's refusal by its size and k, if any.
  SpectralStageResult check(const SpectrumObservation& observation) const;

  config::SpectralServiceConfig config_;
  std::int64_t step_ns_, history_ns_, max_gap_ns_;
  std::unique_ptr<SpectrumPredictor> predictor_;
  core::SourceTable<std::deque<SpectrumObservation>> sources_;
};

}  // namespace roadcast::forecast

// Stream 2 behind an interface: from a source's recent spectra, the spectra (and theta') of the
// next steps. The persistence forecast below is the baseline; inference::Stream2SpectrumPredictor
// is stream 2's model.
#pragma once

#include <deque>
#include <string>

#include "forecast/spectrum_forecast.h"

namespace roadcast::forecast {

class SpectrumPredictor {
 public:
  virtual ~SpectrumPredictor() = default;
  virtual std::string method() const = 0;
  // history: the source's observations, oldest first, the newest last (never empty).
  virtual SpectrumForecast predict(const std::deque<SpectrumObservation>& history, int steps, std::int64_t step_ns) = 0;
};

// Persistence: every future step holds the last aligned spectrum and theta'. A real baseline,
// meaningful because the spectra are aligned from frame to frame.
class PersistenceSpectrumPredictor : public SpectrumPredictor {
 public:
  std::string method() const override { return "persistence"; }
  SpectrumForecast predict(const std::deque<SpectrumObservation>& history, int steps, std::int64_t step_ns) override;
};

}  // namespace roadcast::forecast

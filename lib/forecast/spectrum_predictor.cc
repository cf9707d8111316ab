#include "forecast/spectrum_predictor.h"

namespace roadcast::forecast {

SpectrumForecast PersistenceSpectrumPredictor::predict(const std::deque<SpectrumObservation>& history, int steps, std::int64_t step_ns) {
  const SpectrumObservation& last = history.back();
  SpectrumForecast f;
  f.stamp_ns = last.stamp_ns;
  f.sequence = last.sequence;
  f.step_ns = step_ns;
  f.ids = last.ids;
  f.methods.assign(last.ids.size(), method());
  f.embedding.assign(static_cast<std::size_t>(steps), last.embedding);
  f.theta_rate.assign(static_cast<std::size_t>(steps), last.theta_rate);
  return f;
}

}  // namespace roadcast::forecast

#include "forecast/track_sampling.h"

#include "forecast/step_sources.h"

namespace roadcast::forecast {

std::optional<Eigen::Matrix2Xd> positions_on_step(const std::deque<TrackSample>& track, int steps, std::int64_t step_ns) {
  const auto sources = step_sources(track.size(), [&](std::size_t i) { return track[i].stamp_ns; }, steps, step_ns);
  if (!sources) return std::nullopt;
  Eigen::Matrix2Xd out(2, steps);
  for (int j = 0; j < steps; ++j) {
    const StepSource& s = (*sources)[static_cast<std::size_t>(j)];
    const TrackSample& b = track[s.before];
    const TrackSample& a = track[s.after];
    out.col(j) << b.x_m + s.weight * (a.x_m - b.x_m), b.y_m + s.weight * (a.y_m - b.y_m);
  }
  return out;
}

}  // namespace roadcast::forecast

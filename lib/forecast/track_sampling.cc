#include "forecast/track_sampling.h"

#include <cstdlib>

namespace roadcast::forecast {

std::optional<Eigen::Matrix2Xd> positions_on_step(const std::deque<TrackSample>& track, int steps, std::int64_t step_ns) {
  if (track.empty() || steps < 1 || step_ns <= 0) return std::nullopt;
  Eigen::Matrix2Xd out(2, steps);
  const std::int64_t last_ns = track.back().stamp_ns;
  std::size_t i = track.size() - 1;  // moves only backwards: one pass over the track
  for (int j = 0; j < steps; ++j) {
    const std::int64_t want_ns = last_ns - static_cast<std::int64_t>(j) * step_ns;
    while (i > 0 && std::llabs(track[i - 1].stamp_ns - want_ns) <= std::llabs(track[i].stamp_ns - want_ns)) --i;
    if (4 * std::llabs(track[i].stamp_ns - want_ns) > step_ns) return std::nullopt;
    out.col(steps - 1 - j) << track[i].x_m, track[i].y_m;
  }
  return out;
}

}  // namespace roadcast::forecast

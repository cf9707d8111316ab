#include "forecast/track_sampling.h"

#include <algorithm>
#include <limits>

#include "forecast/step_sources.h"

namespace roadcast::forecast {

std::optional<Eigen::Matrix2Xd> positions_on_step(const Track& track, int steps, std::int64_t step_ns) {
  const auto sources = step_sources(
      track.size(), [&](std::size_t i) { return track[i].stamp_ns; }, steps, step_ns);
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

Eigen::Matrix2Xd reached_positions_on_step(const Track& track, int steps, std::int64_t step_ns) {
  Eigen::Matrix2Xd out = Eigen::Matrix2Xd::Constant(2, std::max(steps, 0), std::numeric_limits<double>::quiet_NaN());
  if (track.empty() || steps < 1 || step_ns <= 0) return out;
  const __int128 span_ns = static_cast<__int128>(track.back().stamp_ns) - track.front().stamp_ns + step_ns / 4;
  int reached = static_cast<int>(std::min<__int128>(steps, span_ns / step_ns + 1));
  for (; reached > 0; --reached) {
    if (const auto p = positions_on_step(track, reached, step_ns)) {
      out.rightCols(reached) = *p;
      break;
    }
  }
  return out;
}

}  // namespace roadcast::forecast

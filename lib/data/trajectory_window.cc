#include "data/trajectory_window.h"

#include <stdexcept>

#include "core/track.h"

namespace roadcast::data {

std::vector<TrajectoryWindow> make_windows(const core::Scene& scene, const WindowOptions& options) {
  if (options.observed < 1 || options.predicted < 1 || options.stride < 1) {
    throw std::invalid_argument("make_windows: observed, predicted and stride must be positive");
  }
  const int length = options.observed + options.predicted;
  std::vector<TrajectoryWindow> windows;
  for (const auto& [id, track] : core::build_tracks(scene)) {
    const auto& p = track.points;
    // Runs of consecutive grid indices; windows never straddle a gap.
    std::size_t run_start = 0;
    for (std::size_t i = 1; i <= p.size(); ++i) {
      if (i < p.size() && p[i].frame_index == p[i - 1].frame_index + 1) continue;
      for (std::size_t s = run_start; s + length <= i; s += options.stride) {
        TrajectoryWindow w;
        w.scene = scene.name;
        w.agent = id;
        w.cls = track.cls;
        w.first_index = p[s].frame_index;
        w.observed_m.resize(2, options.observed);
        w.future_m.resize(2, options.predicted);
        for (int k = 0; k < length; ++k) {
          const core::Agent& a = p[s + k].agent;
          (k < options.observed ? w.observed_m.col(k) : w.future_m.col(k - options.observed)) << a.x_m, a.y_m;
        }
        windows.push_back(std::move(w));
      }
      run_start = i;
    }
  }
  return windows;
}

}  // namespace roadcast::data

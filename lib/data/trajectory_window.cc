#include "data/trajectory_window.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "core/track.h"

namespace roadcast::data {
namespace {

// The agent's position in a frame of its track, or nullptr when the track has no point there.
const core::Agent* at_frame(const core::Track& track, std::int64_t frame_index) {
  const auto it = std::lower_bound(track.points.begin(), track.points.end(), frame_index,
                                   [](const core::TrackPoint& p, std::int64_t i) { return p.frame_index < i; });
  return it != track.points.end() && it->frame_index == frame_index ? &it->agent : nullptr;
}

// The neighbours of agent `self` in the frame at last_index (options' radius and count), nearest
// first, with their positions over the `observed` frames up to it.
Eigen::MatrixXd neighbours_of(const core::Scene& scene, const std::map<core::AgentId, core::Track>& tracks, core::AgentId self,
                              const core::Agent& agent, std::int64_t last_index, int observed, const WindowOptions& options) {
  const core::Frame* last = scene.frame_at(last_index);
  std::vector<std::pair<double, core::AgentId>> near;
  for (const core::Agent& a : last->agents) {
    const double d = std::hypot(a.x_m - agent.x_m, a.y_m - agent.y_m);
    if (a.id != self && d < options.neighbour_radius_m) near.emplace_back(d, a.id);
  }
  std::sort(near.begin(), near.end());
  if (options.max_neighbours > 0 && near.size() > options.max_neighbours) near.resize(options.max_neighbours);
  Eigen::MatrixXd out =
      Eigen::MatrixXd::Constant(2 * static_cast<Eigen::Index>(near.size()), observed, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t j = 0; j < near.size(); ++j) {
    const core::Track& track = tracks.at(near[j].second);
    for (int k = 0; k < observed; ++k) {
      if (const core::Agent* a = at_frame(track, last_index - observed + 1 + k)) {
        out.block<2, 1>(2 * static_cast<Eigen::Index>(j), k) << a->x_m, a->y_m;
      }
    }
  }
  return out;
}

}  // namespace

std::vector<TrajectoryWindow> make_windows(const core::Scene& scene, const WindowOptions& options) {
  if (options.observed < 1 || options.predicted < 1 || options.stride < 1 || !(options.neighbour_radius_m >= 0.0)) {
    throw std::invalid_argument("make_windows: observed, predicted and stride must be positive, the neighbour radius not negative");
  }
  const int length = options.observed + options.predicted;
  std::vector<TrajectoryWindow> windows;
  const auto tracks = core::build_tracks(scene);
  for (const auto& [id, track] : tracks) {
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
        const core::Agent& last = p[s + length - 1].agent;
        if (last.has_heading) w.final_heading_rad = last.heading_rad;
        if (last.has_velocity) w.final_speed_mps = std::hypot(last.vx_mps, last.vy_mps);
        if (options.neighbour_radius_m > 0.0) {
          const core::TrackPoint& last = p[s + options.observed - 1];
          w.neighbours_m = neighbours_of(scene, tracks, id, last.agent, last.frame_index, options.observed, options);
        }
        windows.push_back(std::move(w));
      }
      run_start = i;
    }
  }
  return windows;
}

}  // namespace roadcast::data

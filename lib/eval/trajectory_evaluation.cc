#include "eval/trajectory_evaluation.h"

#include <algorithm>
#include <stdexcept>

namespace roadcast::eval {
namespace {

constexpr std::size_t kBatch = 1024;

}  // namespace

forecast::Track observed_track(const data::TrajectoryWindow& w, std::int64_t step_ns) {
  forecast::Track track;
  for (Eigen::Index t = 0; t < w.observed_m.cols(); ++t) {
    track.push_back({(w.first_index + t) * step_ns, w.observed_m(0, t), w.observed_m(1, t)});
  }
  return track;
}

std::vector<forecast::Track> neighbour_tracks(const data::TrajectoryWindow& w, std::int64_t step_ns) {
  std::vector<forecast::Track> out;
  const Eigen::Index last = w.neighbours_m.cols() - 1;
  for (Eigen::Index r = 0; r + 1 < w.neighbours_m.rows(); r += 2) {
    forecast::Track track;
    for (Eigen::Index t = last; t >= 0 && w.neighbours_m.block<2, 1>(r, t).allFinite(); --t) {
      track.push_front({(w.first_index + t) * step_ns, w.neighbours_m(r, t), w.neighbours_m(r + 1, t)});
    }
    if (!track.empty()) out.push_back(std::move(track));
  }
  return out;
}

WindowTracks window_tracks(const std::vector<const data::TrajectoryWindow*>& windows, std::int64_t step_ns, bool with_neighbours) {
  WindowTracks out;
  out.tracks.reserve(windows.size());
  for (const auto* w : windows) {
    out.tracks.push_back(observed_track(*w, step_ns));
    if (with_neighbours) out.neighbours.push_back(neighbour_tracks(*w, step_ns));
  }
  for (const auto& t : out.tracks) out.track_pointers.push_back(&t);
  for (const auto& around : out.neighbours) {
    auto& pointers = out.neighbour_pointers.emplace_back();
    for (const auto& t : around) pointers.push_back(&t);
  }
  return out;
}

TrajectoryScorer score_predictor(forecast::TrajectoryPredictor& predictor, const std::vector<data::TrajectoryWindow>& windows,
                                 std::int64_t step_ns, double miss_threshold_m, const std::vector<int>& top_k) {
  if (windows.empty()) throw std::invalid_argument("score_predictor: no windows");
  const int steps = static_cast<int>(windows.front().future_m.cols());
  TrajectoryScorer scorer(steps, static_cast<double>(step_ns) * 1e-9, miss_threshold_m, top_k);
  for (std::size_t start = 0; start < windows.size(); start += kBatch) {
    const std::size_t end = std::min(windows.size(), start + kBatch);
    std::vector<const data::TrajectoryWindow*> batch;
    std::vector<core::AgentClass> classes;
    for (std::size_t k = start; k < end; ++k) {
      batch.push_back(&windows[k]);
      classes.push_back(windows[k].cls);
    }
    const WindowTracks t = window_tracks(batch, step_ns, predictor.neighbour_reach().reads());
    const forecast::TrajectoryRequest request{step_ns, steps, 0, classes};
    const auto forecasts = predictor.predict(t.track_pointers, request, t.neighbour_pointers);
    for (std::size_t k = start; k < end; ++k) {
      const auto& f = forecasts[k - start];
      if (!f) {
        throw std::runtime_error(predictor.method() + " gave no forecast for " + windows[k].scene + " agent " +
                                 std::to_string(windows[k].agent) + " at frame " + std::to_string(windows[k].first_index));
      }
      scorer.add(f->modes, windows[k].future_m, windows[k].final_heading_rad, windows[k].final_speed_mps);
    }
  }
  return scorer;
}

std::vector<data::TrajectoryWindow> windows_of(const std::vector<core::Scene>& scenes, const data::WindowOptions& options) {
  std::vector<data::TrajectoryWindow> all;
  for (const core::Scene& s : scenes) {
    auto w = data::make_windows(s, options);
    all.insert(all.end(), std::make_move_iterator(w.begin()), std::make_move_iterator(w.end()));
  }
  return all;
}

}  // namespace roadcast::eval

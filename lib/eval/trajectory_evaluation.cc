#include "eval/trajectory_evaluation.h"

#include <algorithm>
#include <stdexcept>

#include "eval/trajectory_scorer.h"

namespace roadcast::eval {
namespace {

constexpr std::size_t kBatch = 1024;

}  // namespace

std::deque<forecast::TrackSample> observed_track(const data::TrajectoryWindow& w, std::int64_t step_ns) {
  std::deque<forecast::TrackSample> track;
  for (Eigen::Index t = 0; t < w.observed_m.cols(); ++t) {
    track.push_back({(w.first_index + t) * step_ns, w.observed_m(0, t), w.observed_m(1, t)});
  }
  return track;
}

report::MethodScore evaluate_predictor(forecast::TrajectoryPredictor& predictor,
                                       const std::vector<data::TrajectoryWindow>& windows, std::int64_t step_ns,
                                       double miss_threshold_m, const std::string& kind, const std::vector<int>& top_k) {
  if (windows.empty()) return report::MethodScore();
  const int steps = static_cast<int>(windows.front().future_m.cols());
  TrajectoryScorer scorer(steps, miss_threshold_m, top_k);
  const forecast::TrajectoryRequest request{step_ns, steps};
  for (std::size_t start = 0; start < windows.size(); start += kBatch) {
    const std::size_t end = std::min(windows.size(), start + kBatch);
    std::vector<std::deque<forecast::TrackSample>> tracks;
    tracks.reserve(end - start);
    for (std::size_t k = start; k < end; ++k) tracks.push_back(observed_track(windows[k], step_ns));
    std::vector<const std::deque<forecast::TrackSample>*> pointers;
    for (const auto& t : tracks) pointers.push_back(&t);
    const auto forecasts = predictor.predict(pointers, request);
    for (std::size_t k = start; k < end; ++k) {
      const auto& f = forecasts[k - start];
      if (!f) {
        throw std::runtime_error(predictor.method() + " gave no forecast for " + windows[k].scene + " agent " +
                                 std::to_string(windows[k].agent) + " at frame " + std::to_string(windows[k].first_index));
      }
      scorer.add(f->modes, windows[k].future_m);
    }
  }
  return scorer.score(predictor.method(), kind);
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

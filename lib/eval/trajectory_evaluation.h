// Running a trajectory predictor over evaluation windows exactly as a service would: each window's
// observed positions become a track stamped on the dataset's step (its recorded neighbours too,
// for a predictor that reads them), all go through the predictor's batched predict, and each
// forecast is scored against the window's recorded future.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "data/trajectory_window.h"
#include "eval/trajectory_scorer.h"
#include "forecast/trajectory_predictor.h"

namespace roadcast::eval {

// The observed part only: the future never reaches the predictor.
forecast::Track observed_track(const data::TrajectoryWindow& window, std::int64_t step_ns);
// The window's neighbours as a service holds them: each its latest unbroken run of sightings up
// to the last observed frame, on the same stamps.
std::vector<forecast::Track> neighbour_tracks(const data::TrajectoryWindow& window, std::int64_t step_ns);
// What predict() takes of windows' tracks and neighbours (kept alive by the caller); no
// neighbour lists for a predictor that reads none.
struct WindowTracks {
  std::vector<forecast::Track> tracks;
  std::vector<std::vector<forecast::Track>> neighbours;
  std::vector<const forecast::Track*> track_pointers;
  forecast::NeighbourTracks neighbour_pointers;
};
WindowTracks window_tracks(const std::vector<const data::TrajectoryWindow*>& windows, std::int64_t step_ns, bool with_neighbours);

// The predictor's forecasts of the windows, scored. Throws std::runtime_error when the predictor
// leaves a full window without a forecast. top_k: the K of minADE_K and its kin. The windows are
// of one horizon, at least one.
TrajectoryScorer score_predictor(forecast::TrajectoryPredictor& predictor, const std::vector<data::TrajectoryWindow>& windows,
                                 std::int64_t step_ns, double miss_threshold_m, const std::vector<int>& top_k = {1, 6});

// Windows of all scenes, with the selection's observed, predicted and stride (and the neighbours
// within the largest radius any evaluated predictor reads).
std::vector<data::TrajectoryWindow> windows_of(const std::vector<core::Scene>& scenes, const data::WindowOptions& options);

}  // namespace roadcast::eval

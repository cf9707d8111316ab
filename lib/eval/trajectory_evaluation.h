// Running a trajectory predictor over evaluation windows exactly as a service would: each window's
// observed positions become a track stamped on the dataset's step, all go through the predictor's
// batched predict, and each forecast is scored against the window's recorded future.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "data/trajectory_window.h"
#include "eval_report.pb.h"
#include "forecast/trajectory_predictor.h"

namespace roadcast::eval {

// The observed part only: the future never reaches the predictor.
std::deque<forecast::TrackSample> observed_track(const data::TrajectoryWindow& window, std::int64_t step_ns);

// Throws std::runtime_error when the predictor leaves a full window without a forecast. top_k: the
// K of minADE_K and its kin (TrajectoryScorer).
report::MethodScore evaluate_predictor(forecast::TrajectoryPredictor& predictor,
                                       const std::vector<data::TrajectoryWindow>& windows, std::int64_t step_ns,
                                       double miss_threshold_m, const std::string& kind, const std::vector<int>& top_k = {1, 6});

// Windows of all scenes, with the selection's observed, predicted and stride.
std::vector<data::TrajectoryWindow> windows_of(const std::vector<core::Scene>& scenes, const data::WindowOptions& options);

}  // namespace roadcast::eval

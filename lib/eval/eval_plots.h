// roadcast-eval's three plots: RMSE against horizon per method, theta' over time per agent
// coloured by its label (the paper's behavior figure), and forecasts with their 2-sigma ellipses
// over a scene.
#pragma once

#include <string>
#include <vector>

#include "data/dataset_selection.h"
#include "data/trajectory_window.h"
#include "eval_report.pb.h"
#include "forecast/trajectory_predictor.h"
#include "inspect_config.pb.h"

namespace roadcast::eval {

// From the report's first split.
std::string rmse_plot(const report::EvalReport& report);

// Up to max_agents agents of `scene`: their theta' over time, coloured by the true style
// (synthetic) or by the truth's rule on their last theta' (recordings).
std::string theta_plot(const core::Scene& scene, const data::SelectedScenes& selected, const config::InspectConfig& config,
                       const report::BehaviorReport& behavior, std::size_t max_agents = 40);

// The window start of `scene` with the most agents, the max_agents of them nearest the first,
// each method's forecast with ellipses at every whole second.
std::string forecast_plot(const core::Scene& scene, const data::WindowOptions& options,
                          const std::vector<forecast::TrajectoryPredictor*>& methods, std::size_t max_agents = 12);

}  // namespace roadcast::eval

// Behavior forecasts scored on trajectory windows. Per window, at its last observed frame: theta'
// (what the behavior service reads; stream 2 holds it, so the forecast label is the rule on it)
// and the agent's speed over the observed window against its DGG neighbours' (the simple
// baseline). The truth is the driver's style on synthetic scenes, and on recordings the rule
// applied to the true future graphs (theta' at the window's last future frame), with the
// training split's theta' tertiles as its thresholds (about a third per class). Both methods'
// thresholds are calibrated on the training windows by weighted accuracy, the same way. A learned
// classifier (trained apart by roadcast-train, on synthetic styles) is scored on the same windows
// from the features of the window's observed frames.
#pragma once

#include <map>
#include <optional>
#include <vector>

#include "behavior/behavior_rule.h"
#include "data/dataset_selection.h"
#include "data/trajectory_window.h"
#include "eval_report.pb.h"
#include "inference/behavior_classifier_model.h"
#include "inspect_config.pb.h"

namespace roadcast::eval {

struct BehaviorWindow {
  std::optional<double> theta_rate_observed;  // 1/s, at the last observed frame
  std::optional<double> theta_rate_future;    // 1/s, at the last future frame (the truth's input)
  std::optional<data::DriverStyle> style;     // synthetic only
  std::optional<double> relative_speed;       // own speed / mean neighbour speed - 1
  std::optional<Eigen::VectorXd> features;    // behavior::behavior_features() at the last observed frame
};

// One per window, in order. config: the graph stage's (mu, spectrum, theta' window) and variant.
std::vector<BehaviorWindow> behavior_windows(const std::vector<core::Scene>& scenes, const std::vector<data::TrajectoryWindow>& windows,
                                             const data::SelectedScenes& selected, const config::InspectConfig& config);

// Scores the rule on theta' and the relative-speed baseline on the same test windows (those with a
// truth, a defined theta' and neighbours), calibrated on the training windows.
// With a classifier (named model_id), it is scored on the same windows; a window without features
// counts as UNKNOWN, i.e. wrong.
report::BehaviorReport evaluate_behavior(const std::vector<BehaviorWindow>& train, const std::vector<BehaviorWindow>& test,
                                         const inference::BehaviorClassifierModel* classifier = nullptr, const std::string& model_id = "");

}  // namespace roadcast::eval

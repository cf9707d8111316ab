// Forecasts drawn over a scene (SVG, world frame, equal scale on both axes): per agent its
// observed track, its recorded future and each method's forecast means with 2-sigma ellipses at
// chosen steps.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "forecast/trajectory_predictor.h"

namespace roadcast::eval {

struct SceneAgentPlot {
  Eigen::Matrix2Xd observed_m;
  Eigen::Matrix2Xd future_m;
  std::vector<forecast::GaussianSteps> forecasts;  // one per method, in methods order
};

// ellipse_steps: 0-based future steps whose 2-sigma ellipses are drawn.
std::string svg_scene_plot(const std::string& title, const std::vector<std::string>& methods, const std::vector<SceneAgentPlot>& agents,
                           const std::vector<int>& ellipse_steps);

// The 2-sigma ellipse of a Gaussian: semi-axes (m) and the rotation of the first (rad).
struct Ellipse {
  double a_m, b_m, angle_rad;
};
Ellipse two_sigma_ellipse(const forecast::GaussianStep& g);

}  // namespace roadcast::eval

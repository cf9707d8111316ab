// Training and evaluation samples: per agent, `observed` consecutive positions followed by
// `predicted` future ones, on consecutive grid frames (a gap ends a window).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/scene.h"

namespace roadcast::data {

struct TrajectoryWindow {
  std::string scene;
  core::AgentId agent = 0;
  core::AgentClass cls = core::AgentClass::kCar;
  std::int64_t first_index = 0;  // grid index of the first observed frame
  Eigen::Matrix2Xd observed_m;   // 2 x observed, world frame, as recorded
  Eigen::Matrix2Xd future_m;     // 2 x predicted: ground truth, never modified
  // The truth's heading and speed at the last predicted step, as recorded; NaN where the source
  // records none (INTERACTION's vehicles record both: psi_rad, vx and vy).
  double final_heading_rad = std::numeric_limits<double>::quiet_NaN();
  double final_speed_mps = std::numeric_limits<double>::quiet_NaN();
  // The other agents closer than WindowOptions::neighbour_radius_m to the agent in its last
  // observed frame (the max_neighbours nearest of them), nearest first: rows 2j and 2j + 1 are neighbour j's world positions in each
  // observed frame (columns as observed_m), NaN in a frame without it. No rows without a radius.
  Eigen::MatrixXd neighbours_m;
};

struct WindowOptions {
  int observed = 20;
  int predicted = 30;
  int stride = 1;                   // frames between the starts of an agent's successive windows
  double neighbour_radius_m = 0.0;  // 0: no neighbours recorded
  std::size_t max_neighbours = 0;   // the nearest this many of them; 0: all
};

std::vector<TrajectoryWindow> make_windows(const core::Scene& scene, const WindowOptions& options);

}  // namespace roadcast::data

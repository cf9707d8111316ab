// What stream 1 sees of an agent and what it predicts, in the agent's own frame (origin at its last
// observed position, x along its recent heading). Training, evaluation and the service all observe
// through this one function, so the model never sees inputs made another way.
//
// Inputs, per observed step after the first: the position (x, y) and the displacement from the
// step before (dx, dy), in the agent frame, metres. The residual option predicts the offset from
// constant velocity (velocity averaged over velocity_steps, itself in the agent frame).
#pragma once

#include <Eigen/Core>

#include "forecast/agent_frame.h"

namespace roadcast::learned {

inline constexpr int kStream1InputSize = 4;

struct Stream1Geometry {
  int observed_steps = 20;
  int predicted_steps = 30;
  double step_s = 0.1;
  int heading_steps = 5;
  int velocity_steps = 5;
  bool residual = true;
};

struct Stream1Observation {
  forecast::AgentFrameTransform frame;
  Eigen::MatrixXd inputs;        // kStream1InputSize x (observed_steps - 1), not normalized
  Eigen::Vector2d velocity_mps;  // agent frame, averaged over velocity_steps
};

// observed_m: 2 x observed_steps world positions, oldest first. Throws std::invalid_argument on
// another width.
Stream1Observation observe(const Eigen::Matrix2Xd& observed_m, const Stream1Geometry& geometry);

// Where the model's output for future step s (0-based) is measured from, agent frame: the
// constant-velocity position with the residual option, the origin without.
Eigen::Vector2d reference_m(const Stream1Observation& observation, const Stream1Geometry& geometry, int step);

}  // namespace roadcast::learned

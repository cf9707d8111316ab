// The agent-centric frame stream 1 works in: origin at the agent's last observed position, x axis
// along its heading. Positions go in; means and covariances come back out to the world frame (a
// covariance rotates with the frame, so sigma_x, sigma_y and rho all change), for many agents at
// once (AgentFrames).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "forecast/trajectory_predictor.h"

namespace roadcast::forecast {

class AgentFrameTransform {
 public:
  // origin: last observed position; heading_rad: direction of the agent's x axis in the world.
  AgentFrameTransform(Eigen::Vector2d origin_m, double heading_rad);
  // From observed positions (2 x n, oldest first): origin at the last, heading along the
  // displacement over the last `steps` steps; when it barely moved (under min_displacement_m),
  // along world x.
  static AgentFrameTransform from_positions(const Eigen::Matrix2Xd& observed_m, int steps,
                                            double min_displacement_m = 0.1);

  Eigen::Vector2d to_agent(const Eigen::Vector2d& world_m) const;
  Eigen::Vector2d to_world(const Eigen::Vector2d& agent_m) const;
  double heading_rad() const { return heading_rad_; }
  const Eigen::Matrix2d& rotation() const { return rotation_; }  // agent -> world

 private:
  Eigen::Vector2d origin_m_;
  double heading_rad_;
  Eigen::Matrix2d rotation_;  // agent -> world
};

// Many agents' frames, for mapping Gaussians to the world by the thousand: the serving path maps
// every mode of every step of every agent, so the arithmetic runs down columns of agents, where
// the compiler vectorizes it (its square roots and divisions most of all).
class AgentFrames {
 public:
  explicit AgentFrames(const std::vector<AgentFrameTransform>& frames);
  Eigen::Index size() const { return origin_x_m_.size(); }

  // gaussians: size() x 5m; row j holds m Gaussians in agent j's frame, five columns each (mean x,
  // mean y, sigma x, sigma y, rho), replaced by the same Gaussians in the world frame: the mean
  // moved and rotated, the covariance R S R^T.
  void to_world(Eigen::Ref<Eigen::ArrayXXd> gaussians) const;

 private:
  Eigen::ArrayXd origin_x_m_, origin_y_m_, cos_, sin_;
};

}  // namespace roadcast::forecast

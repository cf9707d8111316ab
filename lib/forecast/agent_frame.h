// The agent-centric frame stream 1 works in: origin at the agent's last observed position, x axis
// along its heading. Positions go in; means and covariances come back out to the world frame (a
// covariance rotates with the frame, so sigma_x, sigma_y and rho all change).
#pragma once

#include <Eigen/Core>

namespace roadcast::forecast {

class AgentFrameTransform {
 public:
  // origin: last observed position; heading_rad: direction of the agent's x axis in the world.
  AgentFrameTransform(Eigen::Vector2d origin_m, double heading_rad);
  // From observed positions (2 x n, oldest first): origin at the last, heading along the
  // displacement over the last `steps` steps; when it barely moved (under min_displacement_m),
  // along world x.
  static AgentFrameTransform from_positions(const Eigen::Matrix2Xd& observed_m, int steps, double min_displacement_m = 0.1);

  Eigen::Vector2d to_agent(const Eigen::Vector2d& world_m) const;
  Eigen::Vector2d to_world(const Eigen::Vector2d& agent_m) const;
  // Gaussians in this frame, one a row (mean x, mean y, sigma x, sigma y, rho), turned to the
  // world's axes in place: the means rotated but not moved (the world position is origin_m()
  // plus the mean, added in double: float holds offsets well and map coordinates badly), the
  // covariances R S R^T (so sigma x, sigma y and rho all change), |rho| kept within rho_limit
  // (under 1, where float rounding of a thin ellipse would reach it). Runs down the columns,
  // where the compiler vectorizes it.
  void rotate_to_world(Eigen::Ref<Eigen::Array<float, Eigen::Dynamic, 5>> gaussians, float rho_limit) const;
  const Eigen::Vector2d& origin_m() const { return origin_m_; }
  double heading_rad() const { return heading_rad_; }
  const Eigen::Matrix2d& rotation() const { return rotation_; }  // agent -> world

 private:
  Eigen::Vector2d origin_m_;
  double heading_rad_;
  Eigen::Matrix2d rotation_;  // agent -> world
};

}  // namespace roadcast::forecast

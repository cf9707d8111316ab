#include "forecast/agent_frame.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace roadcast::forecast {

AgentFrameTransform::AgentFrameTransform(Eigen::Vector2d origin_m, double heading_rad)
    : origin_m_(std::move(origin_m)), heading_rad_(heading_rad) {
  const double c = std::cos(heading_rad), s = std::sin(heading_rad);
  rotation_ << c, -s, s, c;
}

AgentFrameTransform AgentFrameTransform::from_positions(const Eigen::Matrix2Xd& observed_m, int steps,
                                                        double min_displacement_m) {
  if (observed_m.cols() == 0) throw std::invalid_argument("AgentFrameTransform: no observed positions");
  const Eigen::Index last = observed_m.cols() - 1;
  const Eigen::Index back = std::min<Eigen::Index>(std::max(steps, 1), last);
  const Eigen::Vector2d d = observed_m.col(last) - observed_m.col(last - back);
  const double heading = d.norm() >= min_displacement_m ? std::atan2(d.y(), d.x()) : 0.0;
  return AgentFrameTransform(observed_m.col(last), heading);
}

Eigen::Vector2d AgentFrameTransform::to_agent(const Eigen::Vector2d& world_m) const {
  return rotation_.transpose() * (world_m - origin_m_);
}

Eigen::Vector2d AgentFrameTransform::to_world(const Eigen::Vector2d& agent_m) const { return origin_m_ + rotation_ * agent_m; }

GaussianStep AgentFrameTransform::to_world(const GaussianStep& g) const {
  const Eigen::Vector2d mean = to_world(Eigen::Vector2d(g.mean_x_m, g.mean_y_m));
  // R S R^T written out for R = [c -s; s c] and S = [a d; d b]: the serving path maps every mode
  // of every step of every agent through here.
  const double c = rotation_(0, 0), s = rotation_(1, 0);
  const double a = g.sigma_x_m * g.sigma_x_m, b = g.sigma_y_m * g.sigma_y_m, d = g.rho * g.sigma_x_m * g.sigma_y_m;
  const double cc = c * c, ss = s * s, cs = c * s;
  const double w00 = cc * a - 2.0 * cs * d + ss * b;
  const double w11 = ss * a + 2.0 * cs * d + cc * b;
  const double w01 = cs * (a - b) + (cc - ss) * d;
  const double sx = std::sqrt(std::max(w00, 0.0)), sy = std::sqrt(std::max(w11, 0.0));
  const double rho = (sx > 0 && sy > 0) ? std::clamp(w01 / (sx * sy), -1.0, 1.0) : 0.0;
  return {mean.x(), mean.y(), sx, sy, rho};
}

}  // namespace roadcast::forecast

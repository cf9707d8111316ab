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

AgentFrames::AgentFrames(const std::vector<AgentFrameTransform>& frames) {
  const auto n = static_cast<Eigen::Index>(frames.size());
  origin_x_m_.resize(n);
  origin_y_m_.resize(n);
  cos_.resize(n);
  sin_.resize(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const AgentFrameTransform& f = frames[static_cast<std::size_t>(j)];
    const Eigen::Vector2d origin = f.to_world(Eigen::Vector2d::Zero());
    origin_x_m_(j) = origin.x();
    origin_y_m_(j) = origin.y();
    cos_(j) = f.rotation()(0, 0);
    sin_(j) = f.rotation()(1, 0);
  }
}

void AgentFrames::to_world(Eigen::Ref<Eigen::ArrayXXd> g) const {
  if (g.rows() != size() || g.cols() % 5 != 0) throw std::invalid_argument("AgentFrames: expected one row per agent, five columns per Gaussian");
  const Eigen::ArrayXd cc = cos_.square(), ss = sin_.square(), cs = cos_ * sin_;
  for (Eigen::Index k = 0; k < g.cols(); k += 5) {
    const Eigen::ArrayXd mx = g.col(k), my = g.col(k + 1);
    g.col(k) = origin_x_m_ + cos_ * mx - sin_ * my;
    g.col(k + 1) = origin_y_m_ + sin_ * mx + cos_ * my;
    // R S R^T written out for R = [c -s; s c] and S = [a d; d b].
    const Eigen::ArrayXd a = g.col(k + 2).square(), b = g.col(k + 3).square(), d = g.col(k + 4) * g.col(k + 2) * g.col(k + 3);
    const Eigen::ArrayXd w00 = cc * a - 2.0 * cs * d + ss * b;
    const Eigen::ArrayXd w11 = ss * a + 2.0 * cs * d + cc * b;
    const Eigen::ArrayXd w01 = cs * (a - b) + (cc - ss) * d;
    g.col(k + 2) = w00.max(0.0).sqrt();
    g.col(k + 3) = w11.max(0.0).sqrt();
    const Eigen::ArrayXd spread = g.col(k + 2) * g.col(k + 3);
    g.col(k + 4) = (spread > 0.0).select((w01 / spread).max(-1.0).min(1.0), 0.0);
  }
}

}  // namespace roadcast::forecast

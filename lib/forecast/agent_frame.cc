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

AgentFrameTransform AgentFrameTransform::from_positions(const Eigen::Matrix2Xd& observed_m, int steps, double min_displacement_m) {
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

void AgentFrameTransform::rotate_to_world(Eigen::Ref<Eigen::Array<float, Eigen::Dynamic, 5>> g, float rho_limit) const {
  const auto c = static_cast<float>(rotation_(0, 0)), s = static_cast<float>(rotation_(1, 0));
  const float cc = c * c, ss = s * s, cs = c * s;
  float* __restrict mx = g.col(0).data();
  float* __restrict my = g.col(1).data();
  float* __restrict sx = g.col(2).data();
  float* __restrict sy = g.col(3).data();
  float* __restrict rho = g.col(4).data();
  for (Eigen::Index i = 0; i < g.rows(); ++i) {
    const float x = mx[i], y = my[i];
    mx[i] = c * x - s * y;
    my[i] = s * x + c * y;
    // R S R^T written out for R = [c -s; s c] and S = [a d; d b].
    const float a = sx[i] * sx[i], b = sy[i] * sy[i], d = rho[i] * sx[i] * sy[i];
    const float w00 = std::max(cc * a - 2.0F * cs * d + ss * b, 0.0F);
    const float w11 = std::max(ss * a + 2.0F * cs * d + cc * b, 0.0F);
    const float w01 = cs * (a - b) + (cc - ss) * d;
    sx[i] = std::sqrt(w00);
    sy[i] = std::sqrt(w11);
    const float spread = sx[i] * sy[i];
    rho[i] = spread > 0.0F ? std::clamp(w01 / spread, -rho_limit, rho_limit) : 0.0F;
  }
}

}  // namespace roadcast::forecast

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

AgentFrameTransform AgentFrameTransform::from_track(const std::deque<TrackSample>& track, int steps,
                                                    double min_displacement_m) {
  if (track.empty()) throw std::invalid_argument("AgentFrameTransform: empty track");
  const TrackSample& last = track.back();
  const std::size_t back = std::min<std::size_t>(static_cast<std::size_t>(std::max(steps, 1)), track.size() - 1);
  const TrackSample& first = track[track.size() - 1 - back];
  const Eigen::Vector2d d(last.x_m - first.x_m, last.y_m - first.y_m);
  const double heading = d.norm() >= min_displacement_m ? std::atan2(d.y(), d.x()) : 0.0;
  return AgentFrameTransform({last.x_m, last.y_m}, heading);
}

Eigen::Vector2d AgentFrameTransform::to_agent(const Eigen::Vector2d& world_m) const {
  return rotation_.transpose() * (world_m - origin_m_);
}

Eigen::Vector2d AgentFrameTransform::to_world(const Eigen::Vector2d& agent_m) const { return origin_m_ + rotation_ * agent_m; }

GaussianStep AgentFrameTransform::to_world(const GaussianStep& g) const {
  const Eigen::Vector2d mean = to_world(Eigen::Vector2d(g.mean_x_m, g.mean_y_m));
  Eigen::Matrix2d cov;
  cov << g.sigma_x_m * g.sigma_x_m, g.rho * g.sigma_x_m * g.sigma_y_m, g.rho * g.sigma_x_m * g.sigma_y_m,
      g.sigma_y_m * g.sigma_y_m;
  const Eigen::Matrix2d w = rotation_ * cov * rotation_.transpose();
  const double sx = std::sqrt(w(0, 0)), sy = std::sqrt(w(1, 1));
  const double rho = (sx > 0 && sy > 0) ? std::clamp(w(0, 1) / (sx * sy), -1.0, 1.0) : 0.0;
  return {mean.x(), mean.y(), sx, sy, rho};
}

}  // namespace roadcast::forecast

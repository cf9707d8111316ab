#include "core/validation_limits.h"

namespace roadcast::core {

ValidationLimits validation_limits(const config::ValidationConfig& c) {
  ValidationLimits l;
  l.max_abs_coordinate_m = c.max_abs_coordinate_m();
  l.max_size_m = c.max_size_m();
  l.max_speed_mps = c.max_speed_mps();
  l.max_agents = c.max_agents();
  l.reject_empty_frames = c.reject_empty_frames();
  return l;
}

ValidationLimits clear_road_limits(const config::ValidationConfig& config) {
  ValidationLimits limits = validation_limits(config);
  limits.reject_empty_frames = false;
  return limits;
}

}  // namespace roadcast::core

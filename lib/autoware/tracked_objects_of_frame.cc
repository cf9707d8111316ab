#include "autoware/tracked_objects_of_frame.h"

#include <cmath>

#include "autoware/object_uuid.h"
#include "autoware/predicted_objects_builder.h"

namespace roadcast::autoware {

namespace {

// The variance of a velocity the recording did not measure: AutowareAdapterConfig's
// unmeasured_speed_sigma_mps default, squared.
constexpr double kUnmeasuredSpeedVariance = 30.0 * 30.0;

}  // namespace

TrackedObjects tracked_objects_of(const core::Frame& frame, std::string_view source_id, const std::string& map_frame) {
  const config::AutowareAdapterConfig::ClassHeights& heights = config::AutowareAdapterConfig::ClassHeights::default_instance();
  TrackedObjects out;
  out.stamp_ns = frame.stamp_ns;
  out.frame_id = map_frame;
  out.objects.reserve(frame.agents.size());
  for (const core::Agent& a : frame.agents) {
    TrackedObject& o = out.objects.emplace_back();
    o.uuid = object_uuid(source_id, a.id);
    o.existence_probability = 1.0F;
    o.classification.assign(1, {static_cast<std::uint8_t>(object_label(a.cls)), 1.0F});
    o.x_m = a.x_m;
    o.y_m = a.y_m;
    o.orientation_xyzw = {0.0, 0.0, std::sin(a.heading_rad / 2.0), std::cos(a.heading_rad / 2.0)};
    if (a.has_velocity) {
      const double c = std::cos(a.heading_rad), s = std::sin(a.heading_rad);
      o.longitudinal_mps = a.vx_mps * c + a.vy_mps * s;
      o.lateral_mps = -a.vx_mps * s + a.vy_mps * c;
    } else {
      o.twist_covariance[0] = kUnmeasuredSpeedVariance;      // (x, x)
      o.twist_covariance[6 + 1] = kUnmeasuredSpeedVariance;  // (y, y)
    }
    o.orientation_availability = static_cast<std::uint8_t>(OrientationAvailability::kAvailable);
    o.shape = {ObjectShape::kBoundingBox, {}, a.length_m, a.width_m, class_height_m(heights, a.cls)};
  }
  return out;
}

}  // namespace roadcast::autoware

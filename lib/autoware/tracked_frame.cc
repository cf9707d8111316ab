#include "autoware/tracked_frame.h"

#include <algorithm>
#include <cmath>

#include "autoware/object_uuid.h"

namespace roadcast::autoware {

namespace {

// Below this speed the direction of motion says nothing of the heading.
constexpr double kHeadingFromMotionMps = 0.5;

double yaw_of(const std::array<double, 4>& q) {
  const auto [x, y, z, w] = q;
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
}

// Length (along the object's x) and width of its shape.
std::array<double, 2> extent_of(const ObjectShape& shape) {
  if (shape.type == ObjectShape::kCylinder) return {shape.x_m, shape.x_m};
  if (shape.type == ObjectShape::kPolygon && !shape.footprint_m.empty()) {
    double min_x = shape.footprint_m[0][0], max_x = min_x, min_y = shape.footprint_m[0][1], max_y = min_y;
    for (const auto& [px, py] : shape.footprint_m) {
      min_x = std::min(min_x, px);
      max_x = std::max(max_x, px);
      min_y = std::min(min_y, py);
      max_y = std::max(max_y, py);
    }
    return {max_x - min_x, max_y - min_y};
  }
  return {shape.x_m, shape.y_m};
}

core::Agent agent_of(const TrackedObject& o) {
  core::Agent a;
  a.id = agent_id_of(o.uuid);
  a.cls = agent_class_of(o.classification);
  a.x_m = o.x_m;
  a.y_m = o.y_m;
  const double yaw = yaw_of(o.orientation_xyzw);
  // The twist is in the frame the orientation gives, whatever is known of the heading.
  a.has_velocity = true;
  a.vx_mps = std::cos(yaw) * o.longitudinal_mps - std::sin(yaw) * o.lateral_mps;
  a.vy_mps = std::sin(yaw) * o.longitudinal_mps + std::cos(yaw) * o.lateral_mps;
  const bool moving = std::hypot(a.vx_mps, a.vy_mps) >= kHeadingFromMotionMps;
  a.heading_rad = yaw;
  const auto availability = static_cast<OrientationAvailability>(o.orientation_availability);
  if (availability == OrientationAvailability::kSignUnknown && moving && std::cos(yaw) * a.vx_mps + std::sin(yaw) * a.vy_mps < 0.0) {
    a.heading_rad = std::remainder(yaw + M_PI, 2.0 * M_PI);  // the other end of the major axis
  } else if (availability != OrientationAvailability::kAvailable && availability != OrientationAvailability::kSignUnknown && moving) {
    a.heading_rad = std::atan2(a.vy_mps, a.vx_mps);  // no orientation: the direction of motion
  }
  const auto [length_m, width_m] = extent_of(o.shape);
  a.length_m = length_m;
  a.width_m = width_m;
  return a;
}

}  // namespace

core::AgentClass agent_class_of(const std::vector<Classification>& classification) {
  const auto best = std::max_element(classification.begin(), classification.end(),
                                     [](const Classification& a, const Classification& b) { return a.probability < b.probability; });
  switch (best == classification.end() ? 0 : best->label) {
    case 1:  // CAR
      return core::AgentClass::kCar;
    case 2:  // TRUCK
    case 3:  // BUS
    case 4:  // TRAILER
      return core::AgentClass::kTruck;
    case 5:  // MOTORCYCLE
    case 6:  // BICYCLE
      return core::AgentClass::kCyclist;
    case 7:  // PEDESTRIAN
      return core::AgentClass::kPedestrian;
    case 0:   // UNKNOWN
    case 8:   // ANIMAL
    case 9:   // HAZARD
    case 10:  // OVER_DRIVABLE
    case 11:  // UNDER_DRIVABLE
      return core::AgentClass::kOther;
    default:
      return static_cast<core::AgentClass>(core::kAgentClassCount);
  }
}

core::Expected<TrackedFrame> to_tracked_frame(const TrackedObjects& objects, const std::string& map_frame, std::uint64_t sequence) {
  if (objects.frame_id != map_frame) {
    return core::Unexpected{"frame_id '" + objects.frame_id + "', not the map frame '" + map_frame + "' (RoadCast runs no TF)"};
  }
  TrackedFrame out;
  out.frame.stamp_ns = objects.stamp_ns;
  out.frame.sequence = sequence;
  out.frame.agents.reserve(objects.objects.size());
  out.identity.reserve(objects.objects.size());
  for (const TrackedObject& o : objects.objects) {
    out.frame.agents.push_back(agent_of(o));
    out.identity.push_back({o.uuid, o.existence_probability, o.classification, o.shape});
  }
  return out;
}

}  // namespace roadcast::autoware

// What Autoware's tracker publishes for one frame (autoware_perception_msgs/msg/TrackedObjects),
// free of DDS: steps/tracked_objects_message.h copies the message into it field for field.
// Positions in the header's frame; the twist in the object's own frame (x along its heading, y to
// its left), as Autoware's tracker gives it.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "autoware/predicted_objects.h"

namespace roadcast::autoware {

// TrackedObjectKinematics.orientation_availability.
enum class OrientationAvailability : std::uint8_t { kUnavailable = 0, kSignUnknown = 1, kAvailable = 2 };

struct TrackedObject {
  std::array<std::uint8_t, 16> uuid{};
  float existence_probability = 0.0F;
  std::vector<Classification> classification;
  double x_m = 0.0, y_m = 0.0;
  std::array<double, 4> orientation_xyzw{0.0, 0.0, 0.0, 1.0};
  Covariance6 pose_covariance{};
  double longitudinal_mps = 0.0;  // twist.linear.x, along the object's heading
  double lateral_mps = 0.0;       // twist.linear.y, to its left
  Covariance6 twist_covariance{};
  std::uint8_t orientation_availability = 0;  // OrientationAvailability's codes; any can arrive
  bool is_stationary = false;
  ObjectShape shape;
};

struct TrackedObjects {
  std::int64_t stamp_ns = 0;  // the header's stamp, the tracker's clock
  std::string frame_id;
  std::vector<TrackedObject> objects;
};

}  // namespace roadcast::autoware

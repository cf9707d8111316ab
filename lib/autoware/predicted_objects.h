// What roadcast-autoware publishes for one frame, in Autoware's terms
// (autoware_perception_msgs/msg/PredictedObjects), free of DDS: steps/predicted_objects_message.h
// copies it into the message field for field. Positions in the source's world frame (header
// frame_id), z = 0; headings about z, counter-clockwise from x.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace roadcast::autoware {

// autoware_perception_msgs/msg/ObjectClassification's labels RoadCast's classes map to.
enum class ObjectLabel : std::uint8_t { kUnknown = 0, kCar = 1, kTruck = 2, kBicycle = 6, kPedestrian = 7 };

// The heading as a unit vector: a path's is its step's direction divided by its length, and the
// message's quaternion follows from it by half-angle formulas, with no trigonometry per pose (sin,
// cos and atan2 were 58 % of the adapter's time at 270 agents).
struct PlanarPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double cos_yaw = 1.0;
  double sin_yaw = 0.0;
  double yaw_rad() const;
};
PlanarPose planar_pose(double x_m, double y_m, double yaw_rad);

// autoware_perception_msgs/msg/ObjectClassification: any label code can arrive.
struct Classification {
  std::uint8_t label = 0;  // ObjectClassification's constants, UNKNOWN = 0 to UNDER_DRIVABLE = 11
  float probability = 0.0F;
};

// autoware_perception_msgs/msg/Shape.
struct ObjectShape {
  enum Type : std::uint8_t { kBoundingBox = 0, kCylinder = 1, kPolygon = 2 };
  std::uint8_t type = kBoundingBox;
  std::vector<std::array<double, 2>> footprint_m;  // polygon points in the object's frame
  double x_m = 0.0, y_m = 0.0, z_m = 0.0;          // box length, width, height; a cylinder's diameter, -, height
};

// Row-major 6 x 6 over (x, y, z, rotation about x, y, z), as geometry_msgs' *WithCovariance.
using Covariance6 = std::array<double, 36>;

// One trajectory mode: the poses from the agent's current one (index 0, at the frame's stamp),
// one per time_step after it.
struct PredictedPath {
  std::vector<PlanarPose> poses;
  std::int64_t time_step_ns = 0;
  float confidence = 0.0F;  // the mode's probability
};

struct PredictedObject {
  std::array<std::uint8_t, 16> uuid{};
  std::vector<Classification> classification;  // RoadCast's class with probability 1, or the tracker's own
  float existence_probability = 1.0F;
  PlanarPose pose;
  Covariance6 pose_covariance{};
  // In the object's own frame, as Autoware's tracked objects give it: x along its heading, y to
  // its left.
  double longitudinal_mps = 0.0;
  double lateral_mps = 0.0;
  Covariance6 twist_covariance{};
  ObjectShape shape;                 // a box of the agent's length and width, or the tracker's own
  std::vector<PredictedPath> paths;  // most likely first
};

inline double PlanarPose::yaw_rad() const { return std::atan2(sin_yaw, cos_yaw); }
inline PlanarPose planar_pose(double x_m, double y_m, double yaw_rad) { return {x_m, y_m, std::cos(yaw_rad), std::sin(yaw_rad)}; }

struct PredictedObjects {
  std::int64_t stamp_ns = 0;  // the frame's stamp, the source's clock
  std::vector<PredictedObject> objects;
};

}  // namespace roadcast::autoware

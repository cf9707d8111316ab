// A TrackedObjects message as Autoware's tracker sends it, two objects with each field a value of
// its own: what ROS 2's decoders read (tests/interop/ros2_cdr_samples.cc) and what the conversion
// into lib/ is checked against (dds_conversion_test.cc).
#pragma once

#include "roadcast_dds/autoware_perception.h"

namespace roadcast::testing {

inline ::autoware_perception_msgs::msg::TrackedObjects tracked_objects_sample() {
  namespace ap = ::autoware_perception_msgs::msg;
  ap::TrackedObjects m;
  m.header().stamp().sec(1'700'000'001);
  m.header().stamp().nanosec(250'000'000);
  m.header().frame_id("map");
  for (int i = 0; i < 2; ++i) {
    ap::TrackedObject& o = m.objects().emplace_back();
    for (std::size_t b = 0; b < 16; ++b) o.object_id().uuid()[b] = static_cast<std::uint8_t>(100 + 16 * i + b);
    o.existence_probability(0.625F);
    ap::ObjectClassification c;
    c.label(ap::ObjectClassification_Constants::BUS);
    c.probability(0.75F);
    o.classification().push_back(c);
    auto& k = o.kinematics();
    k.pose_with_covariance().pose().position().x(30.5 + i);
    k.pose_with_covariance().pose().position().y(-8.25);
    k.pose_with_covariance().pose().orientation().z(0.5);
    k.pose_with_covariance().pose().orientation().w(0.8660254037844386);
    k.pose_with_covariance().covariance()[0] = 0.04;
    k.twist_with_covariance().twist().linear().x(6.5);
    k.twist_with_covariance().twist().linear().y(0.25);
    k.twist_with_covariance().covariance()[7] = 0.09;
    k.acceleration_with_covariance().accel().linear().x(-0.5);
    k.orientation_availability(ap::TrackedObjectKinematics_Constants::SIGN_UNKNOWN);
    k.is_stationary(i == 1);
    o.shape().type(ap::Shape_Constants::POLYGON);
    ::geometry_msgs::msg::Point32 corner;
    corner.x(2.25F);
    corner.y(-1.0F);
    o.shape().footprint().points().push_back(corner);
    o.shape().dimensions().z(3.25);
  }
  return m;
}

}  // namespace roadcast::testing

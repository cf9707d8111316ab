// A writer's offered QoS as rosbag2 keeps it in a channel's `offered_qos_profiles` metadata (the
// MCAP ros2 profile requires the key): a YAML list, one entry per writer on the topic, in the
// integer form of ROS 2 Humble's rmw enums (which later rosbag2 releases read too). History and
// depth are not discovered over DDS: they are written as rmw's "unknown" (3) and 0, as rosbag2 does.
#pragma once

#include <string>
#include <vector>

#include "core/offered_qos.h"

namespace roadcast::mcap {

using core::OfferedQos;

std::string offered_qos_profiles_yaml(const std::vector<OfferedQos>& writers);

}  // namespace roadcast::mcap

// A writer's offered QoS as rosbag2 keeps it in a channel's `offered_qos_profiles` metadata (the
// MCAP ros2 profile requires the key): a YAML list, one entry per writer on the topic, in the
// integer form of ROS 2 Humble's rmw enums (which later rosbag2 releases read too). History and
// depth are not discovered over DDS: they are written as rmw's "unknown" (3) and 0, as rosbag2 does.
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace roadcast::mcap {

struct OfferedQos {
  bool reliable = true;
  bool transient_local = false;
  bool liveliness_manual_by_topic = false;  // false: automatic
  // Durations in seconds; infinity where the writer offers none.
  double deadline_s = std::numeric_limits<double>::infinity();
  double lifespan_s = std::numeric_limits<double>::infinity();
  double liveliness_lease_s = std::numeric_limits<double>::infinity();
};

std::string offered_qos_profiles_yaml(const std::vector<OfferedQos>& writers);

}  // namespace roadcast::mcap

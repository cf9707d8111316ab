// The texts that describe the topic types RoadCast writes to other programs, built into the
// binaries (no path into the source tree): the .msg files of ros2/ (roadcast_msgs and the ROS 2
// and Autoware packages of ros2/interfaces) and the IDL files of idl/.
#pragma once

#include <map>
#include <string>

namespace roadcast::schemas {

// By package resource name: "roadcast_msgs/msg/AgentFrame" -> the text of AgentFrame.msg;
// "geometry_msgs/msg/Pose" -> ros2/interfaces/geometry_msgs/msg/Pose.msg.
const std::map<std::string, std::string>& ros2_message_definitions();
// idl/roadcast.idl, whole.
const std::string& roadcast_idl();
// idl/autoware_perception.idl, whole.
const std::string& autoware_perception_idl();

}  // namespace roadcast::schemas

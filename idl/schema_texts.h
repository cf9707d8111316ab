// The texts that describe RoadCast's topic types to other programs, built into the binaries (no
// path into the source tree): the .msg files of ros2/roadcast_msgs and idl/roadcast.idl.
#pragma once

#include <map>
#include <string>

namespace roadcast::schemas {

// By package resource name: "roadcast_msgs/msg/AgentFrame" -> the text of AgentFrame.msg.
const std::map<std::string, std::string>& ros2_message_definitions();
// idl/roadcast.idl, whole.
const std::string& roadcast_idl();

}  // namespace roadcast::schemas

// The `ros2msg` schema of a ROS 2 message type as MCAP stores it (and rosbag2 writes it): the
// type's .msg text first, then every message type it uses, directly or through another, once each,
// each after a line of 80 '=' and a line "MSG: <package>/<Type>" (rosbag2 names a dependency as a
// field of a .msg names it; ROS 2's decoders resolve "std_msgs/Header" against that name only).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace roadcast::mcap {

// .msg texts by package resource name: "roadcast_msgs/msg/Agent" -> "string id\n...".
using MsgDefinitions = std::map<std::string, std::string>;

// The complex (message) types a .msg text's fields use, as package resource names; a name without
// a package is of `package`. Constants and primitive fields (bounded strings and arrays too) use none.
std::vector<std::string> used_message_types(const std::string& msg_text, const std::string& package);

// Throws std::invalid_argument naming the type when it, or a type it uses, has no definition.
std::string ros2msg_schema(const std::string& type, const MsgDefinitions& definitions);

}  // namespace roadcast::mcap

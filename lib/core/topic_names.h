// RoadCast's topic names, native and under ROS 2's naming, free of DDS so that the keystore's
// permissions name the same topics the programs use (deploy/dds/roadcast-qos.xml and
// dds/qos_profiles.h give their QoS).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace roadcast::core {

inline constexpr const char* kAgentsTopic = "rc/agents";
inline constexpr const char* kGraphTopic = "rc/graph";
inline constexpr const char* kSpectrumForecastTopic = "rc/spectrum_forecast";
inline constexpr const char* kTrajectoryForecastTopic = "rc/trajectory_forecast";
inline constexpr const char* kBehaviorTopic = "rc/behavior";
inline constexpr const char* kStatusTopic = "rc/status";
// roadcast-autoware's default output: the DDS topic of Autoware's ROS 2 topic
// /perception/object_recognition/objects, under either naming (AutowareAdapterConfig.output_topic).
inline constexpr const char* kAutowareObjectsTopic = "rt/perception/object_recognition/objects";
// Autoware's tracker's output, the DDS topic of /perception/object_recognition/tracking/objects:
// what roadcast-autoware-input reads by default (TrackerSource.topic).
inline constexpr const char* kAutowareTrackedObjectsTopic = "rt/perception/object_recognition/tracking/objects";
// roadcast-loadtest's bare floor (LoadProbe), on the data topics' QoS.
inline constexpr const char* kLoadProbeTopic = "rc/loadtest/probe";
// Every topic above, for what must hold of each (their QoS profiles are checked at load).
inline constexpr const char* kTopics[] = {kAgentsTopic,   kGraphTopic,  kSpectrumForecastTopic, kTrajectoryForecastTopic,
                                          kBehaviorTopic, kStatusTopic, kAutowareObjectsTopic,  kAutowareTrackedObjectsTopic,
                                          kLoadProbeTopic};

// How the topics are named on the wire. Native: rc/<name>. ROS 2: rt/roadcast/<name>, the DDS
// topic of the ROS 2 topic /roadcast/<name> (ROS 2 reads only topics under rt/), with every
// endpoint unkeyed, as ROS 2's are (a keyed and an unkeyed endpoint never match). Programs name
// topics by their native names; the participant puts them on the wire in its naming.
enum class TopicNaming { kNative, kRos2 };

inline constexpr std::string_view kNativeTopicPrefix = "rc/";
inline constexpr std::string_view kRos2TopicPrefix = "rt/roadcast/";

// "rc/agents" -> "rt/roadcast/agents" under kRos2; any other name, and every name under kNative, as it is.
inline std::string wire_topic_name(std::string_view native, TopicNaming naming) {
  if (naming == TopicNaming::kNative || native.substr(0, kNativeTopicPrefix.size()) != kNativeTopicPrefix) return std::string(native);
  return std::string(kRos2TopicPrefix) + std::string(native.substr(kNativeTopicPrefix.size()));
}

// The ROS 2 topic whose DDS topic is that name's under ROS 2's naming: "rc/agents" -> "/roadcast/agents"
// (what ROS 2's tools and rosbag2 recordings call it).
inline std::string ros2_topic_name(std::string_view native) {
  std::string name = "/";
  return name.append(wire_topic_name(native, TopicNaming::kRos2), std::string_view("rt/").size());
}

inline const char* topic_naming_name(TopicNaming naming) { return naming == TopicNaming::kRos2 ? "ros2" : "native"; }
inline std::optional<TopicNaming> topic_naming_from_name(std::string_view name) {
  if (name == "native") return TopicNaming::kNative;
  if (name == "ros2") return TopicNaming::kRos2;
  return std::nullopt;
}

}  // namespace roadcast::core

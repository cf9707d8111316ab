// Every RoadCast topic type as JSON (roadcast-echo --json, roadcast-view's status channel) and as
// one readable line; Autoware's PredictedObjects (roadcast-autoware's output) and TrackedObjects
// (its tracker's, roadcast-autoware-input's input) with the field names of their .msg files.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "roadcast_dds/autoware_perception.h"
#include "roadcast_dds/roadcast.h"

namespace roadcast::steps {

nlohmann::json to_json(const ::roadcast_msgs::msg::AgentFrame& s);
nlohmann::json to_json(const ::roadcast_msgs::msg::TrafficGraph& s);
nlohmann::json to_json(const ::roadcast_msgs::msg::SpectrumForecast& s);
nlohmann::json to_json(const ::roadcast_msgs::msg::TrajectoryForecast& s);
nlohmann::json to_json(const ::roadcast_msgs::msg::BehaviorForecast& s);
nlohmann::json to_json(const ::roadcast_msgs::msg::ServiceStatus& s);
nlohmann::json to_json(const ::autoware_perception_msgs::msg::PredictedObjects& s);
nlohmann::json to_json(const ::autoware_perception_msgs::msg::TrackedObjects& s);

std::string summary(const ::roadcast_msgs::msg::AgentFrame& s);
std::string summary(const ::roadcast_msgs::msg::TrafficGraph& s);
std::string summary(const ::roadcast_msgs::msg::SpectrumForecast& s);
std::string summary(const ::roadcast_msgs::msg::TrajectoryForecast& s);
std::string summary(const ::roadcast_msgs::msg::BehaviorForecast& s);
std::string summary(const ::roadcast_msgs::msg::ServiceStatus& s);
std::string summary(const ::autoware_perception_msgs::msg::PredictedObjects& s);
std::string summary(const ::autoware_perception_msgs::msg::TrackedObjects& s);

// The stamp of the source frame a sample came from, ns.
template <typename T>
std::int64_t stamp_ns_of(const T& s) {
  return s.stamp_ns();
}
// Autoware's messages: their header's stamp.
template <typename Message>
std::int64_t header_stamp_ns(const Message& s) {
  return static_cast<std::int64_t>(s.header().stamp().sec()) * 1'000'000'000 + s.header().stamp().nanosec();
}
std::int64_t stamp_ns_of(const ::autoware_perception_msgs::msg::PredictedObjects& s);
std::int64_t stamp_ns_of(const ::autoware_perception_msgs::msg::TrackedObjects& s);

}  // namespace roadcast::steps

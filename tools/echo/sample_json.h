// Every RoadCast topic type as JSON (roadcast-echo --json) and as one readable line.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "roadcast_dds/roadcast.h"

namespace roadcast::echo {

nlohmann::json to_json(const ::roadcast_msgs::msg::AgentFrame& s);
nlohmann::json to_json(const ::roadcast_msgs::msg::TrafficGraph& s);
nlohmann::json to_json(const ::roadcast_msgs::msg::SpectrumForecast& s);
nlohmann::json to_json(const ::roadcast_msgs::msg::TrajectoryForecast& s);
nlohmann::json to_json(const ::roadcast_msgs::msg::BehaviorForecast& s);
nlohmann::json to_json(const ::roadcast_msgs::msg::ServiceStatus& s);

std::string summary(const ::roadcast_msgs::msg::AgentFrame& s);
std::string summary(const ::roadcast_msgs::msg::TrafficGraph& s);
std::string summary(const ::roadcast_msgs::msg::SpectrumForecast& s);
std::string summary(const ::roadcast_msgs::msg::TrajectoryForecast& s);
std::string summary(const ::roadcast_msgs::msg::BehaviorForecast& s);
std::string summary(const ::roadcast_msgs::msg::ServiceStatus& s);

}  // namespace roadcast::echo

// Every RoadCast topic type as JSON (roadcast-echo --json) and as one readable line.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "roadcast_dds/roadcast.h"

namespace roadcast::echo {

nlohmann::json to_json(const ::roadcast::AgentFrame& s);
nlohmann::json to_json(const ::roadcast::TrafficGraph& s);
nlohmann::json to_json(const ::roadcast::SpectrumForecast& s);
nlohmann::json to_json(const ::roadcast::TrajectoryForecast& s);
nlohmann::json to_json(const ::roadcast::BehaviorForecast& s);
nlohmann::json to_json(const ::roadcast::ServiceStatus& s);

std::string summary(const ::roadcast::AgentFrame& s);
std::string summary(const ::roadcast::TrafficGraph& s);
std::string summary(const ::roadcast::SpectrumForecast& s);
std::string summary(const ::roadcast::TrajectoryForecast& s);
std::string summary(const ::roadcast::BehaviorForecast& s);
std::string summary(const ::roadcast::ServiceStatus& s);

}  // namespace roadcast::echo

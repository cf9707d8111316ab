// The forecasting stages' inputs and outputs to and from their DDS samples.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "behavior/behavior_stage.h"
#include "behavior_config.pb.h"
#include "forecast/forecast_part.h"
#include "forecast/spectrum_forecast.h"
#include "forecast/trajectory_stage.h"
#include "roadcast_dds/roadcast.h"

namespace roadcast::dds {

// nullopt, with `error` set, when the arrays disagree in size with the agent count and k.
std::optional<forecast::SpectrumObservation> to_spectrum_observation(const ::roadcast_msgs::msg::TrafficGraph& m,
                                                                     config::BehaviorConfig::ThetaVariant variant, std::string& error);
::roadcast_msgs::msg::SpectrumForecast to_spectrum_forecast_message(const std::string& source_id, const std::string& method,
                                                                    const forecast::SpectrumForecast& f);
// Per step, per agent theta' of an rc/spectrum_forecast sample; nullopt (and `error`) when malformed.
std::optional<std::vector<std::vector<double>>> forecast_theta_rates(const ::roadcast_msgs::msg::SpectrumForecast& m, std::string& error);

// Into `m`, reusing its storage: the service keeps one message for all frames, so that a frame's
// forecasts (270 agents x 30 steps) allocate nothing once the largest frame was seen.
void to_trajectory_message(const std::string& source_id, std::int64_t stamp_ns, std::uint64_t sequence, const std::string& method,
                           std::int64_t step_ns, const core::AgentShard& shard, const std::vector<forecast::AgentForecast>& forecasts,
                           ::roadcast_msgs::msg::TrajectoryForecast& m);

// An rc/trajectory_forecast sample as roadcast-autoware and roadcast-view join it; nullopt (and `error`) when
// malformed: a mode whose sequences differ in length, a shard index not below its count.
std::optional<forecast::ForecastPart> to_forecast_part(const ::roadcast_msgs::msg::TrajectoryForecast& m, std::string& error);

// horizon_s: how far ahead the labels look (the rule: the forecast's horizon; the learned
// classifier labels the driver from the observed window: 0).
::roadcast_msgs::msg::BehaviorForecast to_behavior_message(const std::string& source_id, std::int64_t stamp_ns, std::uint64_t sequence,
                                                           const std::string& method, double horizon_s,
                                                           const std::vector<behavior::AgentLabel>& labels);
::roadcast_msgs::msg::BehaviorForecast to_behavior_message(const ::roadcast_msgs::msg::SpectrumForecast& from, const std::string& method,
                                                           const std::vector<behavior::AgentLabel>& labels);

}  // namespace roadcast::dds

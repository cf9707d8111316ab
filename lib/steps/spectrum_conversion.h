// rc/graph samples as stream 2's observations, its forecasts as rc/spectrum_forecast samples, and
// the theta' the behavior rule reads of them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "behavior_config.pb.h"
#include "forecast/spectrum_forecast.h"
#include "roadcast_dds/roadcast.h"

namespace roadcast::steps {

// nullopt, with `error` set, when the arrays disagree in size with the agent count and k.
std::optional<forecast::SpectrumObservation> to_spectrum_observation(const ::roadcast_msgs::msg::TrafficGraph& m,
                                                                     config::BehaviorConfig::ThetaVariant variant, std::string& error);
::roadcast_msgs::msg::SpectrumForecast to_spectrum_forecast_message(const std::string& source_id, const std::string& method,
                                                                    const forecast::SpectrumForecast& f);
// Per step, per agent theta' of an rc/spectrum_forecast sample; nullopt (and `error`) when malformed.
std::optional<std::vector<std::vector<double>>> forecast_theta_rates(const ::roadcast_msgs::msg::SpectrumForecast& m, std::string& error);

}  // namespace roadcast::steps

// rc/graph samples as stream 2's observations, its forecasts as rc/spectrum_forecast samples, and
// the theta' the behavior rule reads of them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "behavior_config.pb.h"
#include "core/expected.h"
#include "forecast/spectrum_forecast.h"
#include "roadcast_dds/roadcast.h"

namespace roadcast::steps {

// The observation, or the error when the arrays disagree in size with the agent count and k.
core::Expected<forecast::SpectrumObservation> to_spectrum_observation(const ::roadcast_msgs::msg::TrafficGraph& m,
                                                                      config::BehaviorConfig::ThetaVariant variant);
::roadcast_msgs::msg::SpectrumForecast to_spectrum_forecast_message(const std::string& source_id, const std::string& method,
                                                                    const forecast::SpectrumForecast& f);
// Per step, per agent theta' of an rc/spectrum_forecast sample, or the error when malformed.
core::Expected<std::vector<std::vector<double>>> forecast_theta_rates(const ::roadcast_msgs::msg::SpectrumForecast& m);

}  // namespace roadcast::steps

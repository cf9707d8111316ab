// The trajectory predictor a TrajectoryServiceConfig names: the constant-velocity baseline, a
// stream 1 model (with the baseline for tracks too short for it), or the map-based method on the
// config's lanelet2 map. The model file and the map are checked against the config at start, so a
// mismatch stops the service with a message instead of serving forecasts on the wrong step or map.
#pragma once

#include <memory>
#include <string>

#include "forecast/trajectory_predictor.h"
#include "forecast_service_config.pb.h"
#include "lanes/map_based_predictor.h"

namespace roadcast::inference {

// The model shipped in deploy/models (installed as share/roadcast/models), used when the config names none.
std::string default_stream1_model_path();

// config_dir: the folder relative model and map paths are taken from (the config file's). Throws
// std::runtime_error when the model cannot be loaded or does not fit the config, and
// runtime::ConfigError naming the map file, element and why when the map cannot be used.
// The method's parameters as the config gives them.
lanes::MapBasedParameters map_based_parameters(const config::MapBasedConfig& c);

// The config's map, loaded and made ready for the map-based method.
std::shared_ptr<const lanes::MapLanes> load_map_lanes(const config::MapConfig& map, const std::string& config_dir);

std::unique_ptr<forecast::TrajectoryPredictor> make_trajectory_predictor(const config::TrajectoryServiceConfig& config,
                                                                         const std::string& config_dir = ".");

}  // namespace roadcast::inference

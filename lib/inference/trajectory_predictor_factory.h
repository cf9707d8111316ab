// The trajectory predictor a TrajectoryServiceConfig names: the constant-velocity baseline, or a
// stream 1 model (with the baseline for tracks too short for it). The model file is checked
// against the config at start, so a mismatch stops the service with a message instead of serving
// forecasts on the wrong step.
#pragma once

#include <memory>
#include <string>

#include "forecast/trajectory_predictor.h"
#include "forecast_service_config.pb.h"

namespace roadcast::inference {

// The model shipped in deploy/models (installed as share/roadcast/models), used when the config names none.
std::string default_stream1_model_path();

// config_dir: the folder relative model paths are taken from (the config file's). Throws
// std::runtime_error when the model cannot be loaded or does not fit the config.
std::unique_ptr<forecast::TrajectoryPredictor> make_trajectory_predictor(const config::TrajectoryServiceConfig& config,
                                                                         const std::string& config_dir = ".");

}  // namespace roadcast::inference

// How roadcast-behavior gets its learned classifier: the configured model file (relative paths
// from the config file's folder) or the one shipped in deploy/models, loaded and checked at start.
#pragma once

#include <string>

#include "forecast_service_config.pb.h"
#include "inference/behavior_classifier_model.h"

namespace roadcast::inference {

// The model shipped in deploy/models (installed as share/roadcast/models), used when the config names none.
std::string default_behavior_model_path();

struct LoadedBehaviorModel {
  inference::BehaviorClassifierModel model;
  std::string model_id;
  std::string path;
};

// Throws std::runtime_error naming the file when it cannot be read or is not a behavior model
// of the features this build computes.
LoadedBehaviorModel load_behavior_model(const config::BehaviorServiceConfig& config, const std::string& config_dir = ".");

}  // namespace roadcast::inference

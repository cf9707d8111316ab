// How a service gets its model: where the file is (the configured path, relative paths from the
// config file's folder, or the model shipped in deploy/models) and whether the model fits the
// service's config (step, horizon, history), checked at start.
#pragma once

#include <string>

namespace roadcast::inference {

std::string resolve_model_path(const std::string& configured, const std::string& shipped, const std::string& config_dir);

struct ModelShape {
  double step_s = 0.0;
  int predicted_steps = 0;
  int observed_steps = 0;
};

struct ServiceShape {
  double step_s = 0.0;
  int horizon_steps = 0;
  double history_s = 0.0;     // what the service keeps per agent or source
  std::string history_field;  // its config field, for the message
};

// Throws std::runtime_error naming the model (`name`) and what does not fit.
void check_model_fits(const std::string& name, const ModelShape& model, const ServiceShape& service);

}  // namespace roadcast::inference

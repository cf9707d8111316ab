#include "inference/model_path.h"
#include "core/stamp.h"

#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace roadcast::inference {

std::string resolve_model_path(const std::string& configured, const std::string& shipped, const std::string& config_dir) {
  if (configured.empty()) return shipped;
  const std::filesystem::path path(configured);
  return path.is_relative() ? (std::filesystem::path(config_dir) / path).string() : configured;
}

void check_model_fits(const std::string& name, const ModelShape& model, const ServiceShape& service) {
  if (core::seconds_to_ns(model.step_s) != core::seconds_to_ns(service.step_s)) {
    throw std::runtime_error(name + " forecasts steps of " + std::to_string(model.step_s) + " s; the config asks for " +
                             std::to_string(service.step_s) + " s");
  }
  if (service.horizon_steps > model.predicted_steps) {
    throw std::runtime_error(name + " forecasts " + std::to_string(model.predicted_steps) + " steps; the config asks for " +
                             std::to_string(service.horizon_steps));
  }
  const double needed_s = (model.observed_steps - 1) * model.step_s;
  if (service.history_s < needed_s - 1e-9) {
    throw std::runtime_error(name + " observes " + std::to_string(model.observed_steps) + " steps (" + std::to_string(needed_s) +
                             " s); the config keeps " + service.history_field + " " + std::to_string(service.history_s) + " s");
  }
}

}  // namespace roadcast::inference

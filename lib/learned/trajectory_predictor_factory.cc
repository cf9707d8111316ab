#include "learned/trajectory_predictor_factory.h"

#include <cmath>
#include <stdexcept>

#include "forecast/constant_velocity_predictor.h"
#include "learned/fallback_predictor.h"
#include "learned/stream1_predictor.h"
#include "learned/model_path.h"
#include "nn/model_file.h"

namespace roadcast::learned {

std::string default_stream1_model_path() { return ROADCAST_DEFAULT_STREAM1_MODEL; }

std::unique_ptr<forecast::TrajectoryPredictor> make_trajectory_predictor(const config::TrajectoryServiceConfig& config,
                                                                         const std::string& config_dir) {
  const auto& cv = config.constant_velocity();
  auto baseline = std::make_unique<forecast::ConstantVelocityPredictor>(
      forecast::ConstantVelocityParameters{cv.velocity_steps(), cv.sigma0_m(), cv.sigma_growth_mps()});
  if (config.predictor() == config::TrajectoryServiceConfig::CONSTANT_VELOCITY) return baseline;

  const std::string path = resolve_model_path(config.model_path(), default_stream1_model_path(), config_dir);
  const model::ModelFile file = nn::read_model_file(path);
  Stream1Model model = Stream1Model::from_file(file);
  const Stream1Geometry& g = model.geometry();
  const std::string name = path + " (" + file.model_id() + ")";
  if (std::llround(g.step_s * 1e9) != std::llround(config.step_s() * 1e9)) {
    throw std::runtime_error(name + " forecasts steps of " + std::to_string(g.step_s) + " s; the config asks for " +
                             std::to_string(config.step_s()) + " s");
  }
  if (config.horizon_steps() > g.predicted_steps) {
    throw std::runtime_error(name + " forecasts " + std::to_string(g.predicted_steps) + " steps; the config asks for " +
                             std::to_string(config.horizon_steps()));
  }
  if (config.history_samples() < g.observed_steps) {
    throw std::runtime_error(name + " observes " + std::to_string(g.observed_steps) +
                             " samples; the config keeps history_samples " + std::to_string(config.history_samples()));
  }
  auto stream1 = std::make_unique<Stream1Predictor>(std::move(model), file.model_id());
  if (!config.short_track_fallback()) return stream1;
  return std::make_unique<FallbackPredictor>(std::move(stream1), std::move(baseline));
}

}  // namespace roadcast::learned

#include "learned/spectrum_predictor_factory.h"

#include <cmath>
#include <stdexcept>

#include "learned/stream2_spectrum_predictor.h"
#include "learned/model_path.h"
#include "nn/model_file.h"

namespace roadcast::learned {

std::string default_stream2_model_path() { return ROADCAST_DEFAULT_STREAM2_MODEL; }

std::unique_ptr<forecast::SpectrumPredictor> make_spectrum_predictor(const config::SpectralServiceConfig& config,
                                                                     const std::string& config_dir) {
  if (config.predictor() == config::SpectralServiceConfig::PERSISTENCE) {
    return std::make_unique<forecast::PersistenceSpectrumPredictor>();
  }
  const std::string path = resolve_model_path(config.model_path(), default_stream2_model_path(), config_dir);
  const model::ModelFile file = nn::read_model_file(path);
  Stream2Model model = Stream2Model::from_file(file);
  const std::string name = path + " (" + file.model_id() + ")";
  if (std::llround(model.step_s() * 1e9) != std::llround(config.step_s() * 1e9)) {
    throw std::runtime_error(name + " forecasts steps of " + std::to_string(model.step_s()) + " s; the config asks for " +
                             std::to_string(config.step_s()) + " s");
  }
  if (config.horizon_steps() > model.predicted_steps()) {
    throw std::runtime_error(name + " forecasts " + std::to_string(model.predicted_steps()) + " steps; the config asks for " +
                             std::to_string(config.horizon_steps()));
  }
  if (config.history_steps() < model.observed_steps()) {
    throw std::runtime_error(name + " observes " + std::to_string(model.observed_steps()) +
                             " steps; the config keeps history_steps " + std::to_string(config.history_steps()));
  }
  return std::make_unique<Stream2SpectrumPredictor>(std::move(model), file.model_id());
}

}  // namespace roadcast::learned

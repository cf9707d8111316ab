#include "inference/spectrum_predictor_factory.h"

#include "inference/model_path.h"
#include "inference/stream2_spectrum_predictor.h"
#include "nn/model_file.h"
#include "runtime/installed_paths.h"

namespace roadcast::inference {

std::string default_stream2_model_path() { return runtime::data_file("models/stream2-synthetic.rcmodel"); }

std::unique_ptr<forecast::SpectrumPredictor> make_spectrum_predictor(const config::SpectralServiceConfig& config,
                                                                     const std::string& config_dir) {
  if (config.predictor() == config::SpectralServiceConfig::PERSISTENCE) {
    return std::make_unique<forecast::PersistenceSpectrumPredictor>();
  }
  const std::string path = resolve_model_path(config.model_path(), default_stream2_model_path(), config_dir);
  const model::ModelFile file = nn::read_model_file(path);
  Stream2Model model = Stream2Model::from_file(file);
  check_model_fits(path + " (" + file.model_id() + ")", {model.step_s(), model.predicted_steps(), model.observed_steps()},
                   {config.step_s(), config.horizon_steps(), config.history_s(), "history_s"});
  if (model.k() != static_cast<int>(config.k())) {
    throw std::runtime_error(path + " (" + file.model_id() + ") predicts spectra of k " + std::to_string(model.k()) +
                             "; the config's k is " + std::to_string(config.k()));
  }
  return std::make_unique<Stream2SpectrumPredictor>(std::move(model), file.model_id());
}

}  // namespace roadcast::inference

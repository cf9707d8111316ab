#include "inference/behavior_model_loading.h"

#include <stdexcept>

#include "inference/model_path.h"
#include "nn/model_file.h"
#include "runtime/installed_paths.h"

namespace roadcast::inference {

std::string default_behavior_model_path() { return runtime::data_file("models/behavior-synthetic.rcmodel"); }

LoadedBehaviorModel load_behavior_model(const config::BehaviorServiceConfig& config, const std::string& config_dir) {
  const std::string path = resolve_model_path(config.model_path(), default_behavior_model_path(), config_dir);
  const model::ModelFile file = nn::read_model_file(path);
  try {
    return {inference::BehaviorClassifierModel::from_file(file), file.model_id(), path};
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

}  // namespace roadcast::inference

#include "learned/model_path.h"

#include <filesystem>

namespace roadcast::learned {

std::string resolve_model_path(const std::string& configured, const std::string& shipped, const std::string& config_dir) {
  if (configured.empty()) return shipped;
  const std::filesystem::path path(configured);
  return path.is_relative() ? (std::filesystem::path(config_dir) / path).string() : configured;
}

}  // namespace roadcast::learned

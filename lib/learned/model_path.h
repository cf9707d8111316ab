// Where a service finds its model: the configured path (relative paths from the config file's
// folder) or, when none is configured, the model shipped in deploy/models.
#pragma once

#include <string>

namespace roadcast::learned {

std::string resolve_model_path(const std::string& configured, const std::string& shipped, const std::string& config_dir);

}  // namespace roadcast::learned

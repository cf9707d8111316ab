// The flags every RoadCast program shares (--domain, --dds-profile, --log-level), and logging.
#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

namespace roadcast::dds {

struct CommonOptions {
  int domain = 0;
  std::string dds_profile;  // empty: default_dds_profile_path()
  std::string log_level = "info";

  std::string profile_path() const;
};

void add_common_options(CLI::App& app, CommonOptions& options);
// Logs to stderr under `name` at the chosen level.
void setup_logging(const std::string& name, const CommonOptions& options);

}  // namespace roadcast::dds

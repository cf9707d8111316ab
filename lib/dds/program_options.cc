#include "dds/program_options.h"

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "dds/dds_profile.h"

namespace roadcast::dds {

std::string CommonOptions::profile_path() const { return dds_profile.empty() ? default_dds_profile_path() : dds_profile; }

void add_common_options(CLI::App& app, CommonOptions& o) {
  app.add_option("--domain", o.domain, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--dds-profile", o.dds_profile,
                 "Fast DDS XML profile (default: $ROADCAST_DDS_PROFILE, else the loopback-only "
                 "deploy/dds/roadcast-loopback.xml); a profile that cannot be loaded is fatal");
  app.add_option("--log-level", o.log_level, "trace, debug, info, warn, error, critical or off")
      ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}));
}

void setup_logging(const std::string& name, const CommonOptions& o) {
  spdlog::set_default_logger(spdlog::stderr_color_mt(name));
  spdlog::set_level(spdlog::level::from_str(o.log_level));
}

int exit_code_of(const std::function<int()>& body) {
  try {
    return body();
  } catch (const std::exception& e) {
    spdlog::critical("{}", e.what());
    return 1;
  }
}

}  // namespace roadcast::dds

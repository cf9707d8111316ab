#include "dds/program_options.h"

#include "core/program_setup.h"
#include "dds/dds_profile.h"

namespace roadcast::dds {

std::string CommonOptions::profile_path() const { return dds_profile.empty() ? default_dds_profile_path() : dds_profile; }

void add_common_options(CLI::App& app, CommonOptions& o) {
  app.add_option("--domain", o.domain, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--dds-profile", o.dds_profile,
                 "Fast DDS XML profile (default: $ROADCAST_DDS_PROFILE, else the loopback-only "
                 "deploy/dds/roadcast-loopback.xml); a profile that cannot be loaded is fatal");
  core::add_log_level_option(app, o.log_level);
}

void setup_logging(const std::string& name, const CommonOptions& o) { core::setup_logging(name, o.log_level); }

}  // namespace roadcast::dds

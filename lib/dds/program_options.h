// The flags every RoadCast program shares (--domain, --dds-profile, --qos-profile, --keystore,
// --security-required, --identity, --topic-naming, --log-level), and logging. Security fails
// closed: ROADCAST_KEYSTORE set but empty, or no keystore where security is required, is a
// config that cannot run (runtime::ConfigError, exit 78).
#pragma once

#include <functional>
#include <string>

#include <CLI/CLI.hpp>

#include "core/topic_names.h"
#include "dds/dds_profile.h"
#include "dds/participant.h"
#include "dds/qos_profiles.h"

namespace roadcast::dds {

struct CommonOptions {
  int domain = 0;
  std::string dds_profile;        // empty: default_dds_profile_path(secured)
  std::string qos_profile;        // empty: default_qos_profile_path()
  std::string keystore;           // empty: $ROADCAST_KEYSTORE, and when that is unset too, unsecured
  bool require_security = false;  // or $ROADCAST_SECURITY_REQUIRED=1: no keystore is fatal
  std::string identity;           // the keystore identity; add_common_options sets the program's name
  std::string topic_naming;       // "native" or "ros2"; empty: $ROADCAST_TOPIC_NAMING, and when that is unset too, native
  std::string log_level = "info";

  // The keystore folder, "" to run unsecured; throws runtime::ConfigError as said above.
  std::string keystore_dir() const;
  bool security_required() const;
  std::string profile_path() const;
  std::string qos_profile_path() const { return qos_profile.empty() ? default_qos_profile_path() : qos_profile; }
  ParticipantSecurity security() const { return {keystore_dir(), identity}; }
  // --topic-naming, else $ROADCAST_TOPIC_NAMING, else `otherwise` (a service's config); throws
  // runtime::ConfigError for a $ROADCAST_TOPIC_NAMING that names no naming.
  core::TopicNaming naming(core::TopicNaming otherwise = core::TopicNaming::kNative) const;
  // Joins the domain as these options say (DdsParticipant: fatal when a file cannot be loaded), its
  // topics named `naming_now` (a service's from its config: ServiceCommandLine::naming).
  DdsParticipant participant(core::TopicNaming naming_now) const {
    return DdsParticipant(domain, profile_path(), security(), naming_now, qos_profile_path());
  }
  DdsParticipant participant() const { return participant(naming()); }
};

// `program`: the program's name, its identity in a keystore ("roadcast-graph").
void add_common_options(CLI::App& app, CommonOptions& options, const std::string& program);
// Logs to stderr under `name` at the chosen level.
void setup_logging(const std::string& name, const CommonOptions& options);

}  // namespace roadcast::dds

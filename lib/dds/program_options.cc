#include "dds/program_options.h"

#include <cstdlib>

#include "runtime/config_check.h"
#include "runtime/program_setup.h"

namespace roadcast::dds {

std::string CommonOptions::keystore_dir() const {
  std::string dir = keystore;
  if (const char* env = std::getenv("ROADCAST_KEYSTORE"); dir.empty() && env != nullptr) {
    // Set and empty is a deployment's mistake (a variable expanded from nothing), not a choice.
    if (*env == '\0')
      throw runtime::ConfigError("ROADCAST_KEYSTORE is set but empty: name the keystore folder, or unset it to run unsecured");
    dir = env;
  }
  if (dir.empty() && security_required()) {
    throw runtime::ConfigError(
        "security is required (--security-required or ROADCAST_SECURITY_REQUIRED=1) and no keystore is given (--keystore DIR or "
        "ROADCAST_KEYSTORE)");
  }
  return dir;
}

bool CommonOptions::security_required() const {
  const char* env = std::getenv("ROADCAST_SECURITY_REQUIRED");
  if (require_security || env == nullptr) return require_security;
  const std::string value = env;
  if (value == "1") return true;
  if (value == "0") return false;
  throw runtime::ConfigError("ROADCAST_SECURITY_REQUIRED=\"" + value + "\": 1 (a missing credential is fatal) or 0");
}

std::string CommonOptions::profile_path() const {
  return dds_profile.empty() ? default_dds_profile_path(!keystore_dir().empty()) : dds_profile;
}

core::TopicNaming CommonOptions::naming(core::TopicNaming otherwise) const {
  const char* env = std::getenv("ROADCAST_TOPIC_NAMING");
  if (topic_naming.empty() && env == nullptr) return otherwise;
  const std::string name = !topic_naming.empty() ? topic_naming : env;
  if (const std::optional<core::TopicNaming> n = core::topic_naming_from_name(name)) return *n;
  throw runtime::ConfigError("ROADCAST_TOPIC_NAMING=\"" + name + "\": the topic naming is native or ros2");
}

void add_common_options(CLI::App& app, CommonOptions& o, const std::string& program) {
  o.identity = program;
  app.add_option("--domain", o.domain, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--dds-profile", o.dds_profile,
                 "Fast DDS XML profile (default: $ROADCAST_DDS_PROFILE, else the loopback-only "
                 "roadcast-loopback.xml, or with a keystore roadcast-secure-loopback.xml, of the data folder: "
                 "$ROADCAST_DATA_DIR/dds, else ../share/roadcast/dds beside this program); a profile that cannot be "
                 "loaded is fatal");
  app.add_option("--qos-profile", o.qos_profile,
                 "Fast DDS XML file of endpoint QoS profiles: a topic's own (named after it, rc/graph, ...), else its "
                 "kind's (roadcast_data_writer, ...), else RoadCast's built-in one (default: $ROADCAST_QOS_PROFILE, else "
                 "roadcast-qos.xml of the data folder); a file that cannot be loaded is fatal");
  app.add_option("--keystore", o.keystore,
                 "Run under DDS Security as --identity of this roadcast-keystore folder (default: $ROADCAST_KEYSTORE; "
                 "neither: unsecured). Its files are checked at start: a bad one is fatal, naming the file and why");
  app.add_flag("--security-required", o.require_security,
               "Refuse to run unsecured: without a keystore (--keystore or ROADCAST_KEYSTORE) the program stops at start "
               "(default: $ROADCAST_SECURITY_REQUIRED, 1 or 0, else not required)");
  app.add_option("--identity", o.identity, "The keystore identity to run as")->capture_default_str();
  app.add_option("--topic-naming", o.topic_naming,
                 "native: topics rc/<name>; ros2: rt/roadcast/<name>, unkeyed, the DDS topics of the ROS 2 topics "
                 "/roadcast/<name> (default: $ROADCAST_TOPIC_NAMING, else native). Every program of a pipeline must use the same")
      ->check(CLI::IsMember({"native", "ros2"}));
  runtime::add_log_level_option(app, o.log_level);
}

void setup_logging(const std::string& name, const CommonOptions& o) { runtime::setup_logging(name, o.log_level); }

}  // namespace roadcast::dds

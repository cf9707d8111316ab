// Checks a whole config against the bounds its schema states beside each field
// (proto/field_bounds.proto), recursing into every sub-message, set or not (an unset one is its
// defaults, which are checked too): every program runs this at start, before it joins the DDS
// domain, so a bad value stops it with a message instead of failing on the first frame.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <google/protobuf/message.h>

namespace roadcast::runtime {

struct ConfigViolation {
  std::string field;    // path from the top message: "degree.window_s", "rates_hz[2]"
  std::string value;    // as written
  std::string allowed;  // "(0, 3600]", "< shard_count (2)", "finite"
  std::string sibling;  // the field of the same message the bound broken is set by ("shard_count"), if any
};

// Every double is finite; every field with bounds lies in them.
std::vector<ConfigViolation> config_violations(const google::protobuf::Message& config);

// A config that cannot be run. Programs exit with kConfigErrorExitCode on it (EX_CONFIG, which
// the systemd units list in RestartPreventExitStatus: restarting cannot fix a config).
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
inline constexpr int kConfigErrorExitCode = 78;

// Throws ConfigError naming `origin` (the file, or "defaults") and every violation, one a line:
//   graph.pbtxt: degree.window_s = 0: allowed (0, 3600]
void check_config(const google::protobuf::Message& config, const std::string& origin);

}  // namespace roadcast::runtime

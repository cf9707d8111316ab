// Runs the openssl command (Debian's, /usr/bin/openssl unless ROADCAST_OPENSSL names another),
// the one tool that makes and checks RoadCast's keys, certificates and signed documents: the
// plugins accept what it writes, and users can check a keystore with it by hand.
#pragma once

#include <string>
#include <vector>

namespace roadcast::security {

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};

// Throws std::runtime_error when openssl cannot be started.
CommandResult run_openssl(const std::vector<std::string>& args);
// As run_openssl, and throws std::runtime_error naming `what` and openssl's output unless it exits 0.
std::string openssl_or_throw(const std::string& what, const std::vector<std::string>& args);

}  // namespace roadcast::security

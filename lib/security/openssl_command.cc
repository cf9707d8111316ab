#include "security/openssl_command.h"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "util/child_process.h"
#include "util/private_temp_dir.h"
#include "util/text_file.h"

namespace roadcast::security {

CommandResult run_openssl(const std::vector<std::string>& args) {
  const char* named = std::getenv("ROADCAST_OPENSSL");
  const std::string path = named != nullptr && *named != '\0' ? named : "/usr/bin/openssl";
  const util::PrivateTempDir dir;
  const std::filesystem::path out = dir.path() / "openssl.log";
  CommandResult r;
  {
    util::ChildProcess p(path, args, out.string(), true);
    const auto code = p.wait(std::chrono::minutes(2));
    r.exit_code = code.value_or(-1);
  }
  r.output = util::read_text_file(out.string());
  return r;
}

std::string openssl_or_throw(const std::string& what, const std::vector<std::string>& args) {
  CommandResult r = run_openssl(args);
  if (r.exit_code != 0) throw std::runtime_error(what + ": openssl exited " + std::to_string(r.exit_code) + ": " + r.output);
  return r.output;
}

}  // namespace roadcast::security

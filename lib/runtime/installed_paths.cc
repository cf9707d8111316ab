#include "runtime/installed_paths.h"

#include <cstdlib>
#include <stdexcept>

namespace roadcast::runtime {

std::filesystem::path program_dir() {
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) throw std::runtime_error("/proc/self/exe: " + error.message() + " (is /proc mounted?): cannot find this program's data");
  return self.parent_path();
}

std::filesystem::path data_dir() {
  if (const char* env = std::getenv("ROADCAST_DATA_DIR"); env != nullptr && *env != '\0') return env;
  return (program_dir() / ROADCAST_BIN_TO_DATA).lexically_normal();
}

std::string data_file(const std::string& relative) { return (data_dir() / relative).string(); }

}  // namespace roadcast::runtime

#include "util/private_temp_dir.h"

#include <stdlib.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>
#include <system_error>

namespace roadcast::util {

PrivateTempDir::PrivateTempDir() {
  std::string pattern = (std::filesystem::temp_directory_path() / "roadcast-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) {  // mode 0700
    throw std::runtime_error("cannot make a private folder " + pattern + ": " + std::strerror(errno));
  }
  path_ = pattern;
}

PrivateTempDir::~PrivateTempDir() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

}  // namespace roadcast::util

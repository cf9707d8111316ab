// A file of this fuzzing process's own (in TMPDIR, else /tmp), for inputs that programs read
// from a path: each input is written to it anew.
#pragma once

#include <unistd.h>

#include <cstdlib>
#include <string>

namespace roadcast::fuzz {

inline std::string process_temp_file(const std::string& name) {
  const char* tmp = std::getenv("TMPDIR");
  return std::string(tmp != nullptr && *tmp != '\0' ? tmp : "/tmp") + "/roadcast-fuzz-" + std::to_string(getpid()) + "-" + name;
}

}  // namespace roadcast::fuzz

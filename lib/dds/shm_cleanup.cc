#include "dds/shm_cleanup.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <filesystem>
#include <regex>
#include <system_error>

namespace roadcast::dds {
namespace {

// True when a live process holds the lock: flock cannot take it exclusively.
bool held_by_a_live_process(const std::filesystem::path& lock_file) {
  const int fd = open(lock_file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return true;  // cannot tell: leave it
  const bool held = flock(fd, LOCK_EX | LOCK_NB) != 0;
  close(fd);  // releases the lock if it was taken
  return held;
}

void remove_quietly(const std::filesystem::path& p) {
  std::error_code ignored;
  std::filesystem::remove(p, ignored);
}

}  // namespace

ShmCleanup remove_dead_shm_files(const std::string& dir) {
  static const std::regex segment_lock("^fastrtps_[0-9a-z]{16}_(el|sl)$");
  static const std::regex port_lock("^fastrtps_port[0-9]{1,5}_(el|sl)$");
  ShmCleanup out;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(dir, error)) {
    const std::string name = entry.path().filename().string();
    const bool segment = std::regex_match(name, segment_lock);
    const bool port = !segment && std::regex_match(name, port_lock);
    if (!segment && !port) continue;
    if (held_by_a_live_process(entry.path())) {
      ++out.in_use;
      continue;
    }
    const std::string owned = name.substr(0, name.size() - 3);  // without "_el"/"_sl"
    remove_quietly(entry.path().parent_path() / owned);
    remove_quietly(entry.path());
    if (port) {
      remove_quietly(entry.path().parent_path() / ("sem." + owned + "_mutex"));
      ++out.ports_removed;
    } else {
      ++out.segments_removed;
    }
  }
  return out;
}

}  // namespace roadcast::dds

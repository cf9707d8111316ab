#include "dds/profile_file_once.h"

#include <map>
#include <mutex>
#include <stdexcept>

namespace roadcast::dds {

void load_profile_file_once(const std::string& kind, const std::string& path, const std::function<void()>& load) {
  static std::mutex mutex;
  static std::map<std::string, std::string> loaded;  // kind -> path
  const std::lock_guard lock(mutex);
  if (const auto it = loaded.find(kind); it != loaded.end()) {
    if (it->second == path) return;
    throw std::runtime_error(path + ": this process already runs on the " + kind + " of " + it->second + " (one file per process)");
  }
  load();
  loaded.emplace(kind, path);
}

}  // namespace roadcast::dds

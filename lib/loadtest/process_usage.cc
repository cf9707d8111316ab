#include "loadtest/process_usage.h"

#include <sys/utsname.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <thread>

#include <fmt/format.h>

namespace roadcast::loadtest {
namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) return "";
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// "VmRSS:     1234 kB" -> 1234; -1 when absent.
double field_kb(const std::string& status, const std::string& name) {
  const std::size_t at = status.find(name + ":");
  if (at == std::string::npos) return -1;
  std::istringstream in(status.substr(at + name.size() + 1));
  double kb = -1;
  in >> kb;
  return kb;
}

}  // namespace

std::optional<ProcessUsage> parse_process_usage(const std::string& stat, const std::string& status, long ticks_per_s) {
  // The command name (field 2) is in parentheses and may hold spaces: fields count from after it.
  const std::size_t close = stat.rfind(')');
  if (close == std::string::npos || ticks_per_s <= 0) return std::nullopt;
  std::istringstream in(stat.substr(close + 1));
  std::string field;
  double utime = -1, stime = -1;
  // After ')' come state (3), ppid (4), ... utime (14), stime (15).
  for (int i = 3; i <= 15 && in >> field; ++i) {
    if (i == 14) utime = std::stod(field);
    if (i == 15) stime = std::stod(field);
  }
  const double rss_kb = field_kb(status, "VmRSS"), hwm_kb = field_kb(status, "VmHWM");
  if (utime < 0 || stime < 0 || rss_kb < 0 || hwm_kb < 0) return std::nullopt;
  return ProcessUsage{(utime + stime) / static_cast<double>(ticks_per_s), rss_kb / 1024.0, hwm_kb / 1024.0};
}

std::optional<ProcessUsage> read_process_usage(pid_t pid) {
  const std::string dir = "/proc/" + std::to_string(pid);
  return parse_process_usage(read_file(dir + "/stat"), read_file(dir + "/status"), sysconf(_SC_CLK_TCK));
}

std::string machine_description() {
  std::string cpu = "unknown CPU";
  std::istringstream info(read_file("/proc/cpuinfo"));
  for (std::string line; std::getline(info, line);) {
    if (line.rfind("model name", 0) == 0) {
      cpu = line.substr(line.find(':') + 2);
      break;
    }
  }
  const double mem_gib = field_kb(read_file("/proc/meminfo"), "MemTotal") / (1024.0 * 1024.0);
  utsname u{};
  uname(&u);
  return fmt::format("{}, {} cores, {:.1f} GiB, {} {}", cpu, std::thread::hardware_concurrency(), mem_gib, u.sysname, u.release);
}

}  // namespace roadcast::loadtest

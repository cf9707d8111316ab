// A process's CPU time and memory as Linux reports them in /proc/PID/stat and /proc/PID/status.
#pragma once

#include <sys/types.h>

#include <optional>
#include <string>

namespace roadcast::loadtest {

struct ProcessUsage {
  double cpu_s = 0;        // user + system time so far
  double rss_mb = 0;       // resident now (VmRSS)
  double peak_rss_mb = 0;  // resident at most, over its life (VmHWM)
};

// nullopt when the process is gone or /proc cannot be read.
std::optional<ProcessUsage> read_process_usage(pid_t pid);
// Parses the two files' texts (split out for tests).
std::optional<ProcessUsage> parse_process_usage(const std::string& stat, const std::string& status, long ticks_per_s);

// "AMD EPYC ..., 2 cores, 24.0 GiB, Linux 6.1.0-..." from /proc and uname.
std::string machine_description();

}  // namespace roadcast::loadtest

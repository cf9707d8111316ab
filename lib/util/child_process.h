// A child process: spawned from a path and arguments (stdout, and optionally stderr, to a file),
// stopped with a signal, its exit status and time to exit observed. Killed on destruction if it
// is still running, so whoever starts one cannot leave it behind. Used by roadcast-loadtest and
// the multi-process tests.
#pragma once

#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace roadcast::util {

class ChildProcess {
 public:
  // Throws std::runtime_error when it cannot be started. An empty stdout_path keeps the parent's
  // stdout; with merge_stderr, stderr goes to the same file.
  ChildProcess(const std::string& path, const std::vector<std::string>& args, const std::string& stdout_path = "",
               bool merge_stderr = false);
  ~ChildProcess();
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  pid_t pid() const { return pid_; }
  void signal(int sig);
  // The exit code once it exits within `timeout` (a death by signal reads as 128 + signal).
  std::optional<int> wait(std::chrono::milliseconds timeout);
  bool running();
  // SIGTERM, then SIGKILL if it is still running after `grace`; returns the exit code.
  int stop(std::chrono::milliseconds grace);

 private:
  pid_t pid_ = -1;
  std::optional<int> exit_code_;
};

}  // namespace roadcast::util

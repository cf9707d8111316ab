// The systemd side of a service's health (sd_notify, from Debian's libsystemd): READY=1 once it
// serves, WATCHDOG=1 from its processing loop at half the watchdog period systemd asks for
// (WatchdogSec= in the unit; WATCHDOG_USEC to the process), so a loop stuck on one sample stops
// the pings and systemd restarts the service; STOPPING=1 on the way out. Without systemd
// (NOTIFY_SOCKET unset) every call does nothing.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

namespace roadcast::runtime {

class SystemdNotifier {
 public:
  SystemdNotifier();
  void ready(const std::string& status);
  // From the processing loop: pings the watchdog when half its period has passed.
  void loop_alive();
  void stopping();

 private:
  std::chrono::microseconds period_{0};
  std::chrono::steady_clock::time_point last_ping_{};
};

}  // namespace roadcast::runtime

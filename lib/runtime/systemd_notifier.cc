#include "runtime/systemd_notifier.h"

#include <systemd/sd-daemon.h>

namespace roadcast::runtime {

SystemdNotifier::SystemdNotifier() {
  std::uint64_t usec = 0;
  if (sd_watchdog_enabled(0, &usec) > 0) period_ = std::chrono::microseconds(usec);
}

void SystemdNotifier::ready(const std::string& status) {
  sd_notifyf(0, "READY=1\nSTATUS=%s", status.c_str());
  last_ping_ = std::chrono::steady_clock::now();
}

void SystemdNotifier::loop_alive() {
  if (period_.count() == 0) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ping_ < period_ / 2) return;
  sd_notify(0, "WATCHDOG=1");
  last_ping_ = now;
}

void SystemdNotifier::stopping() { sd_notify(0, "STOPPING=1"); }

}  // namespace roadcast::runtime

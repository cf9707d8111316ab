// How often a program logs what it is sent to log again and again (refused input, a failing
// callback): one line per reason per period on the receiver's own clock, however fast the reasons
// come, so a flood of bad input cannot flood the log or slow the program by its logging. The next
// line of a reason says how many of its lines were left out since. Reasons are few and fixed
// (reject reasons, event names); past max_reasons, further ones share one slot. Thread-safe: the
// DDS threads and a service's loop log through one limiter.
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

#include "core/receiver_clock.h"

namespace roadcast::runtime {

class LogLimiter {
 public:
  explicit LogLimiter(std::int64_t period_ns = 1'000'000'000, core::ReceiverClock clock = core::steady_now_ns,
                      std::size_t max_reasons = 256);

  // Whether a line for `reason` may be logged now; if so, how many were left out before it.
  std::optional<std::uint64_t> admit(std::string_view reason);

  // ", 12 more like it left out" after a line that followed left-out ones; empty otherwise.
  static std::string left_out(std::uint64_t count);

 private:
  struct Reason {
    std::int64_t last_logged_ns = 0;
    bool logged = false;
    std::uint64_t left_out = 0;
  };

  std::int64_t period_ns_;
  core::ReceiverClock clock_;
  std::size_t max_reasons_;
  std::mutex mutex_;
  std::map<std::string, Reason, std::less<>> reasons_;
};

}  // namespace roadcast::runtime

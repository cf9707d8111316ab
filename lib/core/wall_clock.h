// Wall-clock now in ns since the epoch: the time base of source stamps and of sample ages (the
// services' own bounds use the steady clock instead, core/receiver_clock.h).
#pragma once

#include <chrono>
#include <cstdint>

namespace roadcast::core {

inline std::int64_t wall_clock_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace roadcast::core

// The receiver's own clock: what bounds state in time, since a source's stamps can lie or jump.
// Monotonic (steady), in ns; tests pass a clock of their own.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>

namespace roadcast::core {

using ReceiverClock = std::function<std::int64_t()>;

inline std::int64_t steady_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace roadcast::core

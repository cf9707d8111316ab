// A program's callback run on one of Fast DDS's threads (receive, discovery). Nothing it throws
// may leave: an exception there ends the process (std::terminate), so a bad_alloc on one hostile
// sample or announcement would end a program that serves everyone else. It is caught, counted
// and logged (one line a second per place, runtime::LogLimiter), and the thread goes on.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

namespace roadcast::dds {

// Runs `callback`; what it throws adds one to `failures` and is logged as "`event` on `where`
// failed (internal_error): ...".
void run_guarded(const std::string& where, const char* event, std::atomic<std::uint64_t>& failures, const std::function<void()>& callback);

}  // namespace roadcast::dds

#include "dds/guarded_callback.h"

#include <spdlog/spdlog.h>

#include "runtime/log_limiter.h"
#include "util/printable.h"

namespace roadcast::dds {
namespace {

// One for the whole process: the reason is the place.
runtime::LogLimiter& failure_log() {
  static runtime::LogLimiter log;
  return log;
}

}  // namespace

void run_guarded(const std::string& where, const char* event, std::atomic<std::uint64_t>& failures, const std::function<void()>& callback) {
  std::string what;
  try {
    callback();
    return;
  } catch (const std::exception& e) {
    what = e.what();
  } catch (...) {
    what = "an exception of unknown type";
  }
  ++failures;
  if (auto left_out = failure_log().admit(where)) {
    spdlog::error("{} on {} failed (internal_error): {}{}", event, where, util::printable(what, 256),
                  runtime::LogLimiter::left_out(*left_out));
  }
}

}  // namespace roadcast::dds

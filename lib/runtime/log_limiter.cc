#include "runtime/log_limiter.h"

namespace roadcast::runtime {

namespace {
constexpr std::string_view kOtherReasons = "(other reasons)";
}

LogLimiter::LogLimiter(std::int64_t period_ns, core::ReceiverClock clock, std::size_t max_reasons)
    : period_ns_(period_ns), clock_(std::move(clock)), max_reasons_(max_reasons) {}

std::optional<std::uint64_t> LogLimiter::admit(std::string_view reason) {
  const std::int64_t now = clock_();
  std::lock_guard lock(mutex_);
  auto it = reasons_.find(reason);
  if (it == reasons_.end()) {
    if (reasons_.size() >= max_reasons_) reason = kOtherReasons;
    it = reasons_.try_emplace(std::string(reason)).first;
  }
  Reason& r = it->second;
  if (r.logged && now - r.last_logged_ns < period_ns_) {
    ++r.left_out;
    return std::nullopt;
  }
  const std::uint64_t left_out = r.left_out;
  r = {now, true, 0};
  return left_out;
}

std::string LogLimiter::left_out(std::uint64_t count) {
  return count == 0 ? std::string() : ", " + std::to_string(count) + " more like it left out";
}

}  // namespace roadcast::runtime

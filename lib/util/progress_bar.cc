#include "util/progress_bar.h"

#include <algorithm>
#include <cmath>
#include <unistd.h>

namespace roadcast::util {
namespace {

constexpr int kBarWidth = 30;
constexpr auto kLinePeriod = std::chrono::seconds(5);

}  // namespace

ProgressBar::ProgressBar(std::string label, std::FILE* out) : label_(std::move(label)), out_(out), terminal_(isatty(fileno(out)) == 1) {}

std::string ProgressBar::format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  } else if (s >= 60) {
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%lds", s);
  }
  return buf;
}

void ProgressBar::update(double done, double total, const std::string& status, double eta_s) {
  const double share = total > 0 ? std::clamp(done / total, 0.0, 1.0) : 0.0;
  const std::string eta = format_duration(eta_s);
  if (terminal_) {
    const int filled = static_cast<int>(share * kBarWidth);
    std::fprintf(out_, "\r%s [%s%s] %3.0f%% %s, eta %s\033[K", label_.c_str(), std::string(static_cast<std::size_t>(filled), '#').c_str(),
                 std::string(static_cast<std::size_t>(kBarWidth - filled), '.').c_str(), 100 * share, status.c_str(), eta.c_str());
    drawn_ = true;
  } else {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_line_ < kLinePeriod && share < 1.0) return;
    last_line_ = now;
    std::fprintf(out_, "%s %3.0f%% %s, eta %s\n", label_.c_str(), 100 * share, status.c_str(), eta.c_str());
  }
  std::fflush(out_);
}

void ProgressBar::finish() {
  if (terminal_ && drawn_) std::fputc('\n', out_);
  drawn_ = false;
  std::fflush(out_);
}

}  // namespace roadcast::util

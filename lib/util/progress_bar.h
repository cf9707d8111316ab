// Progress of long work (training, evaluation, load tests) on stderr: a bar redrawn in place on a
// terminal, a plain line at most every few seconds otherwise (CI logs stay readable).
#pragma once

#include <chrono>
#include <cstdio>
#include <string>

namespace roadcast::util {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label, std::FILE* out = stderr);
  // done of total, with a status text (loss, rate, ...) and the estimated seconds left.
  void update(double done, double total, const std::string& status, double eta_s);
  // Ends the bar's line.
  void finish();

  static std::string format_duration(double seconds);  // "1h02m", "4m05s", "12s"

 private:
  std::string label_;
  std::FILE* out_;
  bool terminal_;
  std::chrono::steady_clock::time_point last_line_{};
  bool drawn_ = false;
};

}  // namespace roadcast::util

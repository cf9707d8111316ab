#include "loadtest/latency_summary.h"

#include <algorithm>
#include <cmath>

namespace roadcast::loadtest {

double percentile(std::vector<double>& values, double p) {
  if (values.empty()) return 0.0;
  std::sort(values.begin(), values.end());
  const double rank = std::ceil(p / 100.0 * static_cast<double>(values.size()));
  const std::size_t index = static_cast<std::size_t>(std::clamp(rank, 1.0, static_cast<double>(values.size()))) - 1;
  return values[index];
}

report::LatencySummary summarize_latency(std::vector<double> latencies_ms) {
  report::LatencySummary s;
  s.set_samples(latencies_ms.size());
  if (latencies_ms.empty()) return s;
  s.set_p50_ms(percentile(latencies_ms, 50));
  s.set_p90_ms(percentile(latencies_ms, 90));
  s.set_p99_ms(percentile(latencies_ms, 99));
  s.set_max_ms(latencies_ms.back());
  return s;
}

}  // namespace roadcast::loadtest

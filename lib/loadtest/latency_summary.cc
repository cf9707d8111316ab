#include "loadtest/latency_summary.h"

#include <algorithm>

#include "util/percentile.h"

namespace roadcast::loadtest {

report::LatencySummary summarize_latency(std::vector<double> latencies_ms) {
  report::LatencySummary s;
  s.set_samples(latencies_ms.size());
  if (latencies_ms.empty()) return s;
  s.set_p50_ms(util::nearest_rank(latencies_ms, 0.5));
  s.set_p90_ms(util::nearest_rank(latencies_ms, 0.9));
  s.set_p99_ms(util::nearest_rank(latencies_ms, 0.99));
  s.set_max_ms(*std::max_element(latencies_ms.begin(), latencies_ms.end()));
  return s;
}

}  // namespace roadcast::loadtest

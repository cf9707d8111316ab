// Percentiles of a set of latencies (nearest rank: each reported value is one that was measured).
#pragma once

#include <vector>

#include "loadtest_report.pb.h"

namespace roadcast::loadtest {

// p in [0, 100] of `values`, which it sorts; 0 for none.
double percentile(std::vector<double>& values, double p);
report::LatencySummary summarize_latency(std::vector<double> latencies_ms);

}  // namespace roadcast::loadtest

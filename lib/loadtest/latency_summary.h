// A set of latencies summarized (util::nearest_rank percentiles: each value one that was measured).
#pragma once

#include <vector>

#include "loadtest_report.pb.h"

namespace roadcast::loadtest {

report::LatencySummary summarize_latency(std::vector<double> latencies_ms);

}  // namespace roadcast::loadtest

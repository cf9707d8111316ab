// The load test report as Markdown (REPORT.md) and its plot of latency against agent count (SVG).
#pragma once

#include <string>

#include "loadtest_report.pb.h"

namespace roadcast::loadtest {

std::string loadtest_markdown(const report::LoadTestReport& report);
// p50 and p99 end-to-end latency of each output topic against agents, synthetic cases at rate_hz.
std::string latency_plot(const report::LoadTestReport& report, double rate_hz);

}  // namespace roadcast::loadtest

// The nearest-rank percentile: the smallest value with at least `fraction` of all values at or
// below it, so every figure reported is one that was measured. Services' processing times, the
// inspect report's distributions and the load test's latencies all use it.
#pragma once

#include <vector>

namespace roadcast::util {

// fraction in (0, 1]; reorders `values` (partially); 0 for none.
double nearest_rank(std::vector<double>& values, double fraction);

}  // namespace roadcast::util

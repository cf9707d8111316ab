#include "inspect/distribution.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "util/percentile.h"

namespace roadcast::inspect {

report::Distribution summarize(std::vector<double> v) {
  report::Distribution d;
  if (v.empty()) return d;
  std::sort(v.begin(), v.end());
  d.set_min(v.front());
  d.set_max(v.back());
  d.set_mean(std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size()));
  d.set_median(v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
  d.set_p99(util::nearest_rank(v, 0.99));  // last: it reorders v
  return d;
}

}  // namespace roadcast::inspect

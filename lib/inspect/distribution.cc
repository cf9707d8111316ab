#include "inspect/distribution.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace roadcast::inspect {

report::Distribution summarize(std::vector<double> v) {
  report::Distribution d;
  if (v.empty()) return d;
  std::sort(v.begin(), v.end());
  const auto rank = [&](double q) {
    const auto i = static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) ;
    return v[std::clamp<std::size_t>(i, 1, v.size()) - 1];
  };
  d.set_min(v.front());
  d.set_max(v.back());
  d.set_mean(std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size()));
  d.set_median(v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
  d.set_p99(rank(0.99));
  return d;
}

}  // namespace roadcast::inspect

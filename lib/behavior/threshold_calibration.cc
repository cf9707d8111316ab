#include "behavior/threshold_calibration.h"

#include <algorithm>
#include <array>
#include <stdexcept>

namespace roadcast::behavior {

Calibration calibrate_thresholds(const std::vector<LabelledRate>& samples, int max_candidates) {
  std::vector<LabelledRate> s;
  for (const auto& x : samples) {
    if (static_cast<int>(x.truth) < kBehaviorClassCount) s.push_back(x);
  }
  if (s.empty()) throw std::invalid_argument("calibrate_thresholds: no labelled samples");
  std::sort(s.begin(), s.end(), [](const auto& a, const auto& b) { return a.theta_rate < b.theta_rate; });

  // Candidate thresholds: below everything, midway between consecutive distinct values (evenly
  // thinned to max_candidates), above everything. Rates are often discrete, so thin the distinct
  // values rather than the samples.
  std::vector<double> distinct;
  for (const auto& x : s) {
    if (distinct.empty() || x.theta_rate > distinct.back()) distinct.push_back(x.theta_rate);
  }
  std::vector<double> cuts{distinct.front() - 1.0, distinct.back() + 1.0};
  const std::size_t gaps = distinct.size() - 1;
  const std::size_t keep = std::min<std::size_t>(gaps, static_cast<std::size_t>(std::max(max_candidates, 1)));
  for (std::size_t q = 0; q < keep; ++q) {
    const std::size_t g = keep == gaps ? q : q * gaps / keep;
    cuts.push_back(0.5 * (distinct[g] + distinct[g + 1]));
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());

  // below[c][class]: samples of the class with rate < cuts[c].
  std::vector<std::array<double, kBehaviorClassCount>> below(cuts.size());
  std::array<double, kBehaviorClassCount> total{};
  for (const auto& x : s) total[static_cast<std::size_t>(x.truth)] += 1;
  std::size_t i = 0;
  std::array<double, kBehaviorClassCount> running{};
  for (std::size_t c = 0; c < cuts.size(); ++c) {
    while (i < s.size() && s[i].theta_rate < cuts[c]) running[static_cast<std::size_t>(s[i++].truth)] += 1;
    below[c] = running;
  }
  int present = 0;
  for (const double t : total) present += t > 0;

  constexpr auto kOver = static_cast<std::size_t>(BehaviorLabel::kOverspeeding);
  constexpr auto kNeut = static_cast<std::size_t>(BehaviorLabel::kNeutral);
  constexpr auto kUnder = static_cast<std::size_t>(BehaviorLabel::kUnderspeeding);
  Calibration best;
  best.weighted_accuracy = -1.0;
  for (std::size_t lo = 0; lo < cuts.size(); ++lo) {
    for (std::size_t hi = lo; hi < cuts.size(); ++hi) {
      // Underspeeding: rate < cuts[lo]; overspeeding: rate > cuts[hi] (no sample sits on a cut).
      double recall = 0.0;
      if (total[kUnder] > 0) recall += below[lo][kUnder] / total[kUnder];
      if (total[kNeut] > 0) recall += (below[hi][kNeut] - below[lo][kNeut]) / total[kNeut];
      if (total[kOver] > 0) recall += (total[kOver] - below[hi][kOver]) / total[kOver];
      const double acc = recall / present;
      if (acc > best.weighted_accuracy) best = {{cuts[hi], cuts[lo]}, acc};
    }
  }
  return best;
}

}  // namespace roadcast::behavior

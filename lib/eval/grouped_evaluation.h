// roadcast-eval's scoring of a split: every method on each group of its windows
// (eval/window_groups.h), each kind of road user apart, pooled over the places, then (with more
// than one place) at each place. A method may have a predictor per place (the map-based method,
// each place with its map) and may serve vehicles only; a pooled score is left out for a method
// that did not score every place of it.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "eval/trajectory_scorer.h"
#include "eval/window_groups.h"
#include "eval_report.pb.h"
#include "forecast/trajectory_predictor.h"

namespace roadcast::eval {

// A method as scored: one predictor everywhere, or the map-based method with each place's map.
struct ScoredMethod {
  std::string kind;  // "baseline" or "learned"
  std::unique_ptr<forecast::TrajectoryPredictor> everywhere;
  std::map<std::string, std::unique_ptr<forecast::TrajectoryPredictor>> at_place;
  bool vehicles_only = false;  // lane paths: no method for pedestrians and cyclists

  // Null where it has no predictor (a place without a map, road users it does not serve).
  forecast::TrajectoryPredictor* for_group(const WindowGroup& g) const;
  // The method its predictors name (every place's predictor names the same one).
  std::string name() const;
};

// The method's scores of the groups it serves, each by that group's predictor, summed (a pool of
// every window, not a mean of means); nullopt when it serves none of them. `each` is told every
// group's own score by its index in `groups`.
std::optional<TrajectoryScorer> pooled_score(const ScoredMethod& method, const std::vector<const WindowGroup*>& groups,
                                             std::int64_t step_ns, double miss_threshold_m, const std::vector<int>& top_k,
                                             const std::function<void(std::size_t, const TrajectoryScorer&)>& each = {});

// The SplitScores of one split's groups, added to `report`; `progress` is told each step.
void score_groups(const std::string& split_name, const std::vector<WindowGroup>& groups, const std::vector<ScoredMethod>& methods,
                  std::int64_t step_ns, double miss_threshold_m, const std::vector<int>& top_k, report::EvalReport& report,
                  const std::function<void(const std::string&)>& progress);

}  // namespace roadcast::eval

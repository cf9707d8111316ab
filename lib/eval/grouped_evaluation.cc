#include "eval/grouped_evaluation.h"

#include <algorithm>
#include <optional>

#include <fmt/format.h>

#include "eval/trajectory_evaluation.h"

namespace roadcast::eval {

forecast::TrajectoryPredictor* ScoredMethod::for_group(const WindowGroup& g) const {
  if (vehicles_only && g.users != RoadUsers::kVehicles) return nullptr;
  if (everywhere) return everywhere.get();
  const auto it = at_place.find(g.place);
  return it == at_place.end() ? nullptr : it->second.get();
}

std::optional<TrajectoryScorer> pooled_score(const ScoredMethod& method, const std::vector<const WindowGroup*>& groups,
                                             std::int64_t step_ns, double miss_threshold_m, const std::vector<int>& top_k,
                                             const std::function<void(std::size_t, const TrajectoryScorer&)>& each) {
  std::optional<TrajectoryScorer> sum;
  for (std::size_t i = 0; i < groups.size(); ++i) {
    forecast::TrajectoryPredictor* predictor = method.for_group(*groups[i]);
    if (predictor == nullptr) continue;
    TrajectoryScorer scored = score_predictor(*predictor, groups[i]->windows, step_ns, miss_threshold_m, top_k);
    if (each) each(i, scored);
    if (sum) {
      sum->merge(scored);
    } else {
      sum.emplace(std::move(scored));
    }
  }
  return sum;
}

std::string ScoredMethod::name() const {
  if (everywhere) return everywhere->method();
  return at_place.empty() ? std::string() : at_place.begin()->second->method();
}

void score_groups(const std::string& split_name, const std::vector<WindowGroup>& groups, const std::vector<ScoredMethod>& methods,
                  std::int64_t step_ns, double miss_threshold_m, const std::vector<int>& top_k, report::EvalReport& report,
                  const std::function<void(const std::string&)>& progress) {
  for (const RoadUsers users : {RoadUsers::kVehicles, RoadUsers::kPedestriansAndCyclists, RoadUsers::kOthers}) {
    std::vector<const WindowGroup*> of_users;
    for (const WindowGroup& g : groups) {
      if (g.users == users) of_users.push_back(&g);
    }
    if (of_users.empty()) continue;
    const std::string users_name = groups.size() == 1 ? split_name : split_name + " · " + road_users_name(users);
    report::SplitScore pooled;
    pooled.set_split(users_name);
    pooled.set_road_users(road_users_name(users));
    std::vector<report::SplitScore> at_places;
    for (const WindowGroup* g : of_users) {
      report::SplitScore& place = at_places.emplace_back();
      place.set_split(users_name + " · " + g->place);
      place.set_road_users(road_users_name(users));
      place.set_place(g->place);
      place.set_scenes(g->scenes);
      place.set_windows(g->windows.size());
      pooled.set_scenes(pooled.scenes() + g->scenes);
      pooled.set_windows(pooled.windows() + g->windows.size());
    }
    for (const ScoredMethod& method : methods) {
      const std::string method_name = method.name();
      const std::optional<TrajectoryScorer> sum =
          pooled_score(method, of_users, step_ns, miss_threshold_m, top_k, [&](std::size_t i, const TrajectoryScorer& scored) {
            progress(fmt::format("{} on {}", method_name, at_places[i].split()));
            *at_places[i].add_methods() = scored.score(method_name, method.kind);
          });
      // Pooled only where the method scored every place: a mean over some places is no pool.
      const bool everywhere = std::all_of(of_users.begin(), of_users.end(), [&](const auto* g) { return method.for_group(*g) != nullptr; });
      if (sum && everywhere) *pooled.add_methods() = sum->score(method_name, method.kind);
    }
    if (of_users.size() == 1) pooled.set_place(of_users.front()->place);
    *report.add_splits() = std::move(pooled);
    if (of_users.size() > 1) {
      for (report::SplitScore& place : at_places) *report.add_splits() = std::move(place);
    }
  }
}

}  // namespace roadcast::eval

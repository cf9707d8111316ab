#include "graph/accumulated_degree.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <vector>

#include "core/least_recent_eviction.h"
#include "core/stamp.h"
#include "core/thinned_history.h"

namespace roadcast::graph {

AccumulatedDegreeTracker::AccumulatedDegreeTracker(const config::DegreeConfig& config, std::size_t max_agents)
    : config_(config),
      window_ns_(core::seconds_to_ns(config.window_s())),
      forget_ns_(core::seconds_to_ns(config.forget_after_s())),
      max_agents_(max_agents),
      max_neighbours_(static_cast<std::size_t>(config.max_remembered_neighbours())) {
  if (window_ns_ <= 0) throw std::invalid_argument("degree window_s must be positive");
}

std::size_t AccumulatedDegreeTracker::update(const core::Frame& frame, const TrafficGraph& graph) {
  const auto n = frame.agents.size();
  if (static_cast<int>(n) != graph.size()) throw std::invalid_argument("degree tracker: graph does not match frame");
  std::vector<AgentState*> states(n);
  std::vector<std::optional<double>> speed(n);
  for (std::size_t i = 0; i < n; ++i) {
    const core::Agent& a = frame.agents[i];
    AgentState& s = agents_[a.id];
    const std::int64_t since_ns = core::stamp_diff_ns(frame.stamp_ns, s.last_stamp_ns);
    if (!s.history.empty() && since_ns > forget_ns_) s = AgentState{};
    if (a.has_velocity) {
      speed[i] = std::hypot(a.vx_mps, a.vy_mps);
    } else if (!s.history.empty() && since_ns > 0) {
      speed[i] = std::hypot(a.x_m - s.last_x_m, a.y_m - s.last_y_m) / (static_cast<double>(since_ns) * 1e-9);
    }
    states[i] = &s;
  }
  for (const Edge& e : graph.edges) {
    for (const auto& [me, other] : {std::pair{e.i, e.j}, std::pair{e.j, e.i}}) {
      if (config_.count_only_slower() && !(speed[me] && speed[other] && *speed[other] < *speed[me])) continue;
      meet(*states[me], graph.ids[other], frame.stamp_ns);
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    AgentState& s = *states[i];
    core::append_thinned(s.history, Sample{frame.stamp_ns, static_cast<double>(s.theta), graph.degree[static_cast<Eigen::Index>(i)]},
                         window_ns_, window_ns_ / kSamplesPerWindow, [](const Sample& x) { return x.stamp_ns; });
    s.last_stamp_ns = frame.stamp_ns;
    s.last_x_m = frame.agents[i].x_m;
    s.last_y_m = frame.agents[i].y_m;
    s.speed_mps = speed[i];
  }
  for (auto it = agents_.begin(); it != agents_.end();) {
    it = core::stamp_diff_ns(frame.stamp_ns, it->second.last_stamp_ns) > forget_ns_ ? agents_.erase(it) : std::next(it);
  }
  return core::evict_least_recent(agents_, max_agents_, frame.stamp_ns, [](const AgentState& state) { return state.last_stamp_ns; });
}

void AccumulatedDegreeTracker::meet(AgentState& s, core::AgentId other, std::int64_t stamp_ns) const {
  auto it = std::lower_bound(s.met.begin(), s.met.end(), other, [](const Met& m, core::AgentId id) { return m.id < id; });
  if (it != s.met.end() && it->id == other) {
    it->last_met_ns = stamp_ns;
    return;
  }
  ++s.theta;
  if (s.met.size() >= max_neighbours_) {
    const auto oldest =
        std::min_element(s.met.begin(), s.met.end(), [](const Met& a, const Met& b) { return a.last_met_ns < b.last_met_ns; });
    const bool before = oldest < it;
    s.met.erase(oldest);
    if (before) --it;  // the insertion point moved down with the erase
  }
  s.met.insert(it, Met{other, stamp_ns});
}

std::size_t AccumulatedDegreeTracker::remembered_neighbours(core::AgentId id) const {
  const auto it = agents_.find(id);
  return it == agents_.end() ? 0 : it->second.met.size();
}

std::optional<double> AccumulatedDegreeTracker::theta(core::AgentId id) const {
  const auto it = agents_.find(id);
  if (it == agents_.end() || it->second.history.empty()) return std::nullopt;
  return it->second.history.back().theta;
}

std::optional<double> AccumulatedDegreeTracker::theta_rate(core::AgentId id, ThetaVariant variant) const {
  const auto it = agents_.find(id);
  if (it == agents_.end() || it->second.history.size() < 2) return std::nullopt;
  const Sample& first = it->second.history.front();
  const Sample& last = it->second.history.back();
  const std::int64_t span_ns = core::stamp_diff_ns(last.stamp_ns, first.stamp_ns);
  // Allow a tenth of a window of slack for stamps that jitter around the grid.
  if (span_ns < window_ns_ - window_ns_ / 10) return std::nullopt;
  const double change =
      variant == config::BehaviorConfig::WEIGHTED_DEGREE ? last.weighted_degree - first.weighted_degree : last.theta - first.theta;
  return change / (static_cast<double>(span_ns) * 1e-9);
}

}  // namespace roadcast::graph

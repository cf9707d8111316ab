#include "forecast/agent_history.h"

#include <iterator>

#include "core/least_recent_eviction.h"
#include "core/stamp.h"
#include "core/thinned_history.h"

namespace roadcast::forecast {

AgentHistory::AgentHistory(AgentHistoryLimits limits) : limits_(limits) {}

std::size_t AgentHistory::update(const core::Frame& frame) {
  const auto stamp_of = [](const TrackSample& s) { return s.stamp_ns; };
  for (const core::Agent& a : frame.agents) {
    Track& t = tracks_[a.id];
    // A sighting after a long gap (occlusion) would fake a velocity: start afresh.
    if (!t.empty() && core::stamp_diff_ns(frame.stamp_ns, t.back().stamp_ns) > limits_.max_gap_ns) t.clear();
    core::append_thinned(t, TrackSample{frame.stamp_ns, a.x_m, a.y_m}, limits_.history_ns, limits_.min_spacing_ns, stamp_of);
  }
  for (auto it = tracks_.begin(); it != tracks_.end();) {
    it = core::stamp_diff_ns(frame.stamp_ns, it->second.back().stamp_ns) > limits_.forget_after_ns ? tracks_.erase(it) : std::next(it);
  }
  return core::evict_least_recent(tracks_, limits_.max_agents, frame.stamp_ns, [](const Track& t) { return t.back().stamp_ns; });
}

const Track* AgentHistory::track(core::AgentId id) const {
  const auto it = tracks_.find(id);
  return it == tracks_.end() ? nullptr : &it->second;
}

void update_history(AgentHistory& history, const core::Frame& frame, const core::ServiceEventSink& events, const std::string& source_id) {
  if (const std::size_t evicted = history.update(frame); evicted > 0 && events) {
    events(core::ServiceEvent::kAgentEvicted, source_id, evicted);
  }
}

}  // namespace roadcast::forecast

#include "forecast/agent_history.h"

#include <algorithm>
#include <iterator>

#include "core/least_recent_eviction.h"
#include "core/stamp.h"

namespace roadcast::forecast {

AgentHistory::AgentHistory(std::size_t max_samples, std::int64_t forget_after_ns, std::size_t max_agents)
    : max_samples_(std::max<std::size_t>(max_samples, 2)), forget_after_ns_(forget_after_ns), max_agents_(max_agents) {}

std::size_t AgentHistory::update(const core::Frame& frame) {
  for (const core::Agent& a : frame.agents) {
    std::deque<TrackSample>& t = tracks_[a.id];
    if (t.size() >= 2) {
      // A sighting after a gap (occlusion, dropped frames) would fake a velocity: start afresh.
      const std::int64_t spacing = core::stamp_diff_ns(t.back().stamp_ns, t[t.size() - 2].stamp_ns);
      if (core::stamp_diff_ns(frame.stamp_ns, t.back().stamp_ns) > core::stamp_add_ns(spacing, spacing / 2)) t.clear();
    }
    t.push_back({frame.stamp_ns, a.x_m, a.y_m});
    if (t.size() > max_samples_) t.pop_front();
  }
  for (auto it = tracks_.begin(); it != tracks_.end();) {
    it = core::stamp_diff_ns(frame.stamp_ns, it->second.back().stamp_ns) > forget_after_ns_ ? tracks_.erase(it) : std::next(it);
  }
  return core::evict_least_recent(tracks_, max_agents_, frame.stamp_ns,
                                  [](const std::deque<TrackSample>& t) { return t.back().stamp_ns; });
}

const std::deque<TrackSample>* AgentHistory::track(core::AgentId id) const {
  const auto it = tracks_.find(id);
  return it == tracks_.end() ? nullptr : &it->second;
}

}  // namespace roadcast::forecast

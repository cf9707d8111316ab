#include "view/scene_assembly.h"

#include <algorithm>
#include <unordered_set>

namespace roadcast::view {

SceneAssembly::SceneAssembly(AssemblyLimits limits, core::ReceiverClock clock) : limits_(limits), clock_(std::move(clock)) {}

std::size_t SceneAssembly::pending_frames() const {
  std::size_t n = 0;
  for (const auto& [id, s] : sources_) n += s.pending.size();
  return n;
}

SceneAssembly::Source* SceneAssembly::source_for(const std::string& source_id, std::int64_t now) {
  auto it = sources_.find(source_id);
  if (it == sources_.end()) {
    if (sources_.size() >= limits_.max_sources) {
      const auto least_recent = std::min_element(sources_.begin(), sources_.end(), [](const auto& a, const auto& b) {
        return a.second.last_arrival_ns < b.second.last_arrival_ns;
      });
      counts_.parts_dropped += least_recent->second.pending.size();
      sources_.erase(least_recent);
      ++counts_.sources_evicted;
    }
    it = sources_.emplace(source_id, Source{}).first;
  }
  it->second.last_arrival_ns = now;
  return &it->second;
}

SceneAssembly::Pending* SceneAssembly::pending_for(Source& s, const std::string& source_id, const Key& key, std::int64_t now,
                                                   std::vector<ViewFrame>& out) {
  if (const auto it = s.pending.find(key); it != s.pending.end()) return &it->second;
  if (s.last_shown_key == key) {
    ++counts_.parts_dropped;  // its frame is on screen already
    return nullptr;
  }
  if (s.pending.size() >= limits_.max_pending) {
    const auto oldest = std::min_element(s.pending.begin(), s.pending.end(),
                                         [](const auto& a, const auto& b) { return a.second.arrival_order < b.second.arrival_order; });
    if (oldest->second.frame) {
      hand_out(s, oldest, out);
    } else {
      ++counts_.parts_dropped;
      s.pending.erase(oldest);
    }
  }
  Pending& p = s.pending[key];
  p.first_arrival_ns = now;
  p.arrival_order = ++arrivals_;
  p.view.source_id = source_id;
  p.view.frame.stamp_ns = key.first;
  p.view.sequence = key.second;
  return &p;
}

void SceneAssembly::note_part(Source& s, Kind kind, std::int64_t now) { s.last_part_ns[kind] = now; }

bool SceneAssembly::complete(const Source& s, const Pending& p, std::int64_t now) const {
  if (!p.frame) return false;
  const auto expected = [&](Kind k) { return s.last_part_ns[k] != 0 && now - s.last_part_ns[k] <= limits_.expect_window_ns; };
  if (expected(kGraph) && !p.view.has_graph) return false;
  if (expected(kLabels) && !p.view.has_labels) return false;
  if (expected(kForecast) && (p.view.forecast_shard_count == 0 || p.shards.size() < p.view.forecast_shard_count)) return false;
  return true;
}

void SceneAssembly::hand_out(Source& s, std::map<Key, Pending>::iterator it, std::vector<ViewFrame>& out) {
  Pending& p = it->second;
  ViewFrame v = std::move(p.view);
  v.frame = std::move(*p.frame);
  for (auto& [index, agents] : p.shards) {
    for (auto& a : agents) v.forecasts.push_back(std::move(a));
  }
  std::unordered_set<core::AgentId> now_in;
  std::vector<core::AgentId> ids;
  for (const core::Agent& a : v.frame.agents) {
    now_in.insert(a.id);
    ids.push_back(a.id);
  }
  for (const core::AgentId id : s.last_shown) {
    if (!now_in.count(id)) v.vanished.push_back(id);
  }
  s.last_shown = std::move(ids);
  s.last_shown_key = it->first;
  s.pending.erase(it);
  out.push_back(std::move(v));
}

void SceneAssembly::hand_out_if_complete(Source& s, const Key& key, std::int64_t now, std::vector<ViewFrame>& out) {
  const auto it = s.pending.find(key);
  if (it != s.pending.end() && complete(s, it->second, now)) hand_out(s, it, out);
}

std::vector<ViewFrame> SceneAssembly::add_agents(const std::string& source_id, std::uint64_t sequence, core::Frame frame) {
  std::vector<ViewFrame> out;
  const std::int64_t now = clock_();
  Source& s = *source_for(source_id, now);
  const Key key{frame.stamp_ns, sequence};
  Pending* p = pending_for(s, source_id, key, now, out);
  if (p == nullptr) return out;
  if (p->frame) {
    ++counts_.parts_refused;
    return out;
  }
  p->frame = std::move(frame);
  p->arrival_order = ++arrivals_;  // the frame's place in the source's order: when its agents came
  // A later frame's agents: the earlier frames are shown with what they have.
  const std::uint64_t order = p->arrival_order;
  std::vector<std::map<Key, Pending>::iterator> earlier;
  for (auto it = s.pending.begin(); it != s.pending.end(); ++it) {
    if (it->second.frame && it->second.arrival_order < order) earlier.push_back(it);
  }
  std::sort(earlier.begin(), earlier.end(), [](const auto& a, const auto& b) { return a->second.arrival_order < b->second.arrival_order; });
  for (const auto& it : earlier) hand_out(s, it, out);
  hand_out_if_complete(s, key, now, out);
  return out;
}

template <typename Take>
std::vector<ViewFrame> SceneAssembly::add_part(const std::string& source_id, const Key& key, Kind kind, Take&& take) {
  std::vector<ViewFrame> out;
  const std::int64_t now = clock_();
  Source& s = *source_for(source_id, now);
  note_part(s, kind, now);
  Pending* p = pending_for(s, source_id, key, now, out);
  if (p == nullptr) return out;
  if (!take(*p)) {
    ++counts_.parts_refused;
    return out;
  }
  hand_out_if_complete(s, key, now, out);
  return out;
}

std::vector<ViewFrame> SceneAssembly::add_graph(const std::string& source_id, std::int64_t stamp_ns, std::uint64_t sequence,
                                                std::vector<Edge> edges) {
  return add_part(source_id, {stamp_ns, sequence}, kGraph, [&](Pending& p) {
    if (p.view.has_graph) return false;
    p.view.edges = std::move(edges);
    p.view.has_graph = true;
    return true;
  });
}

std::vector<ViewFrame> SceneAssembly::add_forecast(forecast::ForecastPart part) {
  const std::string source_id = part.source_id;
  return add_part(source_id, {part.stamp_ns, part.sequence}, kForecast, [&](Pending& p) {
    if ((p.view.forecast_shard_count != 0 && p.view.forecast_shard_count != part.shard_count) || p.shards.count(part.shard_index)) {
      return false;
    }
    p.view.forecast_shard_count = part.shard_count;
    p.view.step_ns = part.step_ns;
    p.shards[part.shard_index] = std::move(part.agents);
    p.view.forecast_shards_in = static_cast<std::uint32_t>(p.shards.size());
    return true;
  });
}

std::vector<ViewFrame> SceneAssembly::add_labels(const std::string& source_id, std::int64_t stamp_ns, std::uint64_t sequence,
                                                 std::unordered_map<core::AgentId, behavior::BehaviorLabel> labels) {
  return add_part(source_id, {stamp_ns, sequence}, kLabels, [&](Pending& p) {
    if (p.view.has_labels) return false;
    p.view.labels = std::move(labels);
    p.view.has_labels = true;
    return true;
  });
}

std::vector<ViewFrame> SceneAssembly::expire() {
  std::vector<ViewFrame> out;
  const std::int64_t now = clock_();
  for (auto src = sources_.begin(); src != sources_.end();) {
    Source& s = src->second;
    std::vector<std::map<Key, Pending>::iterator> due;
    for (auto it = s.pending.begin(); it != s.pending.end(); ++it) {
      if (now - it->second.first_arrival_ns >= limits_.max_wait_ns) due.push_back(it);
    }
    std::sort(due.begin(), due.end(), [](const auto& a, const auto& b) { return a->second.arrival_order < b->second.arrival_order; });
    for (const auto& it : due) {
      if (it->second.frame) {
        hand_out(s, it, out);
      } else {
        ++counts_.parts_dropped;
        s.pending.erase(it);
      }
    }
    if (now - s.last_arrival_ns > limits_.idle_timeout_ns) {
      counts_.parts_dropped += s.pending.size();
      src = sources_.erase(src);
      ++counts_.sources_evicted;
    } else {
      ++src;
    }
  }
  return out;
}

}  // namespace roadcast::view

#include "view/scene_assembly.h"

#include <unordered_set>

namespace roadcast::view {

SceneAssembly::SceneAssembly(AssemblyLimits limits, core::ReceiverClock clock) : limits_(limits), clock_(std::move(clock)) {}

std::size_t SceneAssembly::pending_frames() const {
  std::size_t n = 0;
  for (const auto& s : sources_) n += s.value.pending.size();
  return n;
}

SceneAssembly::Source& SceneAssembly::source_for(const std::string& source_id, std::int64_t now) {
  auto it = sources_.find(source_id);
  if (it == sources_.end()) {
    if (sources_.size() >= limits_.max_sources) {
      counts_.parts_dropped += sources_.begin()->value.pending.size();
      sources_.erase(sources_.begin());
      ++counts_.sources_evicted;
    }
    it = sources_.emplace_newest(source_id, Source(limits_));
  } else {
    sources_.touch(it);
  }
  it->value.last_arrival_ns = now;
  return it->value;
}

SceneAssembly::Pending::iterator SceneAssembly::pending_for(Source& s, const std::string& source_id, const Key& key, std::int64_t now,
                                                            std::vector<ViewFrame>& out) {
  if (const auto it = s.pending.find(key); it != s.pending.end()) return it;
  if (s.last_shown_key == key) {
    ++counts_.parts_dropped;  // its frame is on screen already
    return s.pending.end();
  }
  std::optional<Pending::Entry> oldest;
  const auto it = s.pending.entry(key, now, oldest);
  if (oldest) let_go(s, std::move(*oldest), out);
  ViewFrame& v = it->value.parts.view;
  v.source_id = source_id;
  v.frame.stamp_ns = key.first;
  v.sequence = key.second;
  return it;
}

bool SceneAssembly::complete(const Source& s, const Parts& p, std::int64_t now) const {
  if (!p.frame) return false;
  const auto expected = [&](Kind k) { return s.last_part_ns[k] != 0 && now - s.last_part_ns[k] <= limits_.expect_window_ns; };
  if (expected(kGraph) && !p.view.has_graph) return false;
  if (expected(kLabels) && !p.view.has_labels) return false;
  if (expected(kForecast) && !p.shards.complete()) return false;
  return true;
}

void SceneAssembly::hand_out(Source& s, Pending::Entry frame, std::vector<ViewFrame>& out) {
  Parts& p = frame.value.parts;
  ViewFrame v = std::move(p.view);
  v.frame = std::move(*p.frame);
  v.step_ns = p.shards.step_ns();
  v.forecast_shard_count = p.shards.count();
  v.forecast_shards_in = p.shards.in();
  v.forecasts = p.shards.take();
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
  s.last_shown_key = frame.key;
  out.push_back(std::move(v));
}

void SceneAssembly::let_go(Source& s, Pending::Entry frame, std::vector<ViewFrame>& out) {
  if (frame.value.parts.frame) {
    hand_out(s, std::move(frame), out);
  } else {
    ++counts_.parts_dropped;
  }
}

void SceneAssembly::hand_out_if_complete(Source& s, Pending::iterator it, std::int64_t now, std::vector<ViewFrame>& out) {
  if (complete(s, it->value.parts, now)) hand_out(s, s.pending.take(it), out);
}

std::vector<ViewFrame> SceneAssembly::add_agents(const std::string& source_id, std::uint64_t sequence, core::Frame frame) {
  std::vector<ViewFrame> out;
  const std::int64_t now = clock_();
  Source& s = source_for(source_id, now);
  const Key key{frame.stamp_ns, sequence};
  const auto it = pending_for(s, source_id, key, now, out);
  if (it == s.pending.end()) return out;
  if (it->value.parts.frame) {
    ++counts_.parts_refused;
    return out;
  }
  it->value.parts.frame = std::move(frame);
  s.pending.touch(it);  // the frame's place in the source's order: when its agents came
  // A later frame's agents: the earlier frames are shown with what they have.
  while (s.pending.begin() != it) {
    auto earlier = s.pending.begin();
    while (earlier != it && !earlier->value.parts.frame) ++earlier;
    if (earlier == it) break;
    hand_out(s, s.pending.take(earlier), out);
  }
  hand_out_if_complete(s, it, now, out);
  return out;
}

template <typename Take>
std::vector<ViewFrame> SceneAssembly::add_part(const std::string& source_id, const Key& key, Kind kind, Take&& take) {
  std::vector<ViewFrame> out;
  const std::int64_t now = clock_();
  Source& s = source_for(source_id, now);
  s.last_part_ns[kind] = now;
  const auto it = pending_for(s, source_id, key, now, out);
  if (it == s.pending.end()) return out;
  if (!take(it->value.parts)) {
    ++counts_.parts_refused;
    return out;
  }
  hand_out_if_complete(s, it, now, out);
  return out;
}

std::vector<ViewFrame> SceneAssembly::add_graph(const std::string& source_id, std::int64_t stamp_ns, std::uint64_t sequence,
                                                std::vector<Edge> edges) {
  return add_part(source_id, {stamp_ns, sequence}, kGraph, [&](Parts& p) {
    if (p.view.has_graph) return false;
    p.view.edges = std::move(edges);
    p.view.has_graph = true;
    return true;
  });
}

std::vector<ViewFrame> SceneAssembly::add_forecast(forecast::ForecastPart part) {
  const std::string source_id = part.source_id;
  return add_part(source_id, {part.stamp_ns, part.sequence}, kForecast,
                  [&](Parts& p) { return p.shards.add(part) == forecast::PartRefusal::kNone; });
}

std::vector<ViewFrame> SceneAssembly::add_labels(const std::string& source_id, std::int64_t stamp_ns, std::uint64_t sequence,
                                                 std::unordered_map<core::AgentId, behavior::BehaviorLabel> labels) {
  return add_part(source_id, {stamp_ns, sequence}, kLabels, [&](Parts& p) {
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
    Source& s = src->value;
    for (Pending::Entry& frame : s.pending.take_due(now)) let_go(s, std::move(frame), out);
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

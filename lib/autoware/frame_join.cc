#include "autoware/frame_join.h"

#include <algorithm>

namespace roadcast::autoware {

FrameJoin::FrameJoin(std::size_t max_pending, std::int64_t max_wait_ns, core::ReceiverClock clock)
    : max_pending_(max_pending), max_wait_ns_(max_wait_ns), clock_(std::move(clock)) {}

FrameJoin::Pending& FrameJoin::entry(const Key& key) {
  auto it = pending_.find(key);
  if (it != pending_.end()) return it->second;
  if (pending_.size() >= max_pending_) {
    // Linear in max_pending, and only when full: the oldest by first arrival on the adapter's clock.
    const auto oldest = std::min_element(pending_.begin(), pending_.end(), [](const auto& a, const auto& b) {
      return a.second.first_arrival_ns < b.second.first_arrival_ns;
    });
    pending_.erase(oldest);
    ++gave_up_;
  }
  Pending& p = pending_[key];
  p.first_arrival_ns = clock_();
  return p;
}

std::optional<JoinedFrame> FrameJoin::complete_if_ready(std::map<Key, Pending>::iterator it) {
  Pending& p = it->second;
  if (!p.frame || p.shard_count == 0 || p.shards.size() != p.shard_count) return std::nullopt;
  JoinedFrame joined;
  joined.source_id = std::get<0>(it->first);
  joined.frame = std::move(*p.frame);
  joined.step_ns = p.step_ns;
  for (auto& [index, agents] : p.shards) {
    std::move(agents.begin(), agents.end(), std::back_inserter(joined.forecasts));
  }
  pending_.erase(it);
  return joined;
}

std::optional<JoinedFrame> FrameJoin::add_agents(const std::string& source_id, core::Frame frame, PartRefusal& refusal) {
  refusal = PartRefusal::kNone;
  const Key key{source_id, frame.stamp_ns, frame.sequence};
  Pending& p = entry(key);
  if (p.frame) {
    refusal = PartRefusal::kDuplicate;
    return std::nullopt;
  }
  p.frame = std::move(frame);
  return complete_if_ready(pending_.find(key));
}

std::optional<JoinedFrame> FrameJoin::add_forecast(forecast::ForecastPart part, PartRefusal& refusal) {
  refusal = PartRefusal::kNone;
  const Key key{part.source_id, part.stamp_ns, part.sequence};
  Pending& p = entry(key);
  if (p.shard_count != 0 && p.shard_count != part.shard_count) {
    refusal = PartRefusal::kShardCountDiffers;
    return std::nullopt;
  }
  if (p.shard_count != 0 && p.step_ns != part.step_ns) {
    refusal = PartRefusal::kStepDiffers;
    return std::nullopt;
  }
  if (!p.shards.try_emplace(part.shard_index, std::move(part.agents)).second) {
    refusal = PartRefusal::kDuplicate;
    return std::nullopt;
  }
  p.shard_count = part.shard_count;
  p.step_ns = part.step_ns;
  return complete_if_ready(pending_.find(key));
}

FrameJoin::Held FrameJoin::held() const {
  Held h;
  const std::string* last_source = nullptr;
  for (const auto& [key, p] : pending_) {
    // Keys sort by source first: a source's frames are next to each other.
    if (last_source == nullptr || *last_source != std::get<0>(key)) ++h.sources;
    last_source = &std::get<0>(key);
    if (p.frame) h.agents += p.frame->agents.size();
    for (const auto& [index, agents] : p.shards) h.agents += agents.size();
  }
  return h;
}

std::size_t FrameJoin::expire() {
  const std::int64_t now = clock_();
  const std::size_t before = pending_.size();
  std::erase_if(pending_, [&](const auto& kv) { return now - kv.second.first_arrival_ns > max_wait_ns_; });
  const std::size_t expired = before - pending_.size();
  gave_up_ += expired;
  return expired;
}

}  // namespace roadcast::autoware

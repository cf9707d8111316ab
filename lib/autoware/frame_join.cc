#include "autoware/frame_join.h"

#include <iterator>

namespace roadcast::autoware {

FrameJoin::FrameJoin(std::size_t max_pending, std::size_t max_agents, std::int64_t max_wait_ns, core::ReceiverClock clock)
    : max_pending_(max_pending), max_agents_(max_agents), max_wait_ns_(max_wait_ns), clock_(std::move(clock)) {}

std::size_t FrameJoin::agents_of(const Pending& p) {
  std::size_t n = p.frame ? p.frame->agents.size() : 0;
  for (const auto& [index, agents] : p.shards) n += agents.size();
  return n;
}

std::map<FrameJoin::Key, FrameJoin::Pending>::iterator FrameJoin::oldest_other_than(const Key* keep) {
  // Linear in max_pending, and only when a bound is reached: by first arrival on the adapter's clock.
  auto oldest = pending_.end();
  for (auto it = pending_.begin(); it != pending_.end(); ++it) {
    if (keep != nullptr && it->first == *keep) continue;
    if (oldest == pending_.end() || it->second.first_arrival_ns < oldest->second.first_arrival_ns) oldest = it;
  }
  return oldest;
}

void FrameJoin::erase(std::map<Key, Pending>::iterator it) {
  agents_ -= agents_of(it->second);
  pending_.erase(it);
}

void FrameJoin::keep_within_agent_budget(const Key& added) {
  while (agents_ > max_agents_) {
    const auto oldest = oldest_other_than(&added);
    if (oldest == pending_.end()) return;  // the frame alone: its size is the validation's bound
    erase(oldest);
    ++gave_up_;
  }
}

FrameJoin::Pending& FrameJoin::entry(const Key& key) {
  auto it = pending_.find(key);
  if (it != pending_.end()) return it->second;
  if (pending_.size() >= max_pending_) {
    erase(oldest_other_than(nullptr));
    ++gave_up_;
  }
  Pending& p = pending_[key];
  p.first_arrival_ns = clock_();
  return p;
}

std::optional<JoinedFrame> FrameJoin::complete_if_ready(std::map<Key, Pending>::iterator it) {
  Pending& p = it->second;
  if (!p.frame || p.shard_count == 0 || p.shards.size() != p.shard_count) return std::nullopt;
  agents_ -= agents_of(p);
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
  agents_ += frame.agents.size();
  p.frame = std::move(frame);
  keep_within_agent_budget(key);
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
  const std::size_t agents = part.agents.size();
  if (!p.shards.try_emplace(part.shard_index, std::move(part.agents)).second) {
    refusal = PartRefusal::kDuplicate;
    return std::nullopt;
  }
  agents_ += agents;
  p.shard_count = part.shard_count;
  p.step_ns = part.step_ns;
  keep_within_agent_budget(key);
  return complete_if_ready(pending_.find(key));
}

FrameJoin::Held FrameJoin::held() const {
  Held h;
  const std::string* last_source = nullptr;
  for (const auto& entry : pending_) {
    const Key& key = entry.first;
    // Keys sort by source first: a source's frames are next to each other.
    if (last_source == nullptr || *last_source != std::get<0>(key)) ++h.sources;
    last_source = &std::get<0>(key);
  }
  h.agents = agents_;
  return h;
}

std::size_t FrameJoin::expire() {
  const std::int64_t now = clock_();
  std::size_t expired = 0;
  for (auto it = pending_.begin(); it != pending_.end();) {
    const auto next = std::next(it);
    if (now - it->second.first_arrival_ns > max_wait_ns_) {
      erase(it);
      ++expired;
    }
    it = next;
  }
  gave_up_ += expired;
  return expired;
}

}  // namespace roadcast::autoware

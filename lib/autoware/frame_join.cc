#include "autoware/frame_join.h"

namespace roadcast::autoware {

FrameJoin::FrameJoin(std::size_t max_pending, std::size_t max_agents, std::int64_t max_wait_ns, core::ReceiverClock clock)
    : max_agents_(max_agents), clock_(std::move(clock)), pending_(max_pending, max_wait_ns) {}

std::size_t FrameJoin::agents_of(const Parts& p) { return (p.frame ? p.frame->agents.size() : 0) + p.shards.agents(); }

void FrameJoin::forget(const Key& key, const Parts& parts) {
  agents_ -= agents_of(parts);
  const auto source = frames_of_source_.find(std::get<0>(key));
  if (--source->second == 0) frames_of_source_.erase(source);
}

void FrameJoin::give_up(Pending::iterator it) {
  forget(it->key, it->value.parts);
  pending_.take(it);
  ++gave_up_;
}

void FrameJoin::keep_within_agent_budget(const Key& added) {
  // The oldest first, by arrival on the adapter's clock; linear in max_pending, and only past the budget.
  for (auto it = pending_.begin(); agents_ > max_agents_ && it != pending_.end();) {
    const auto next = std::next(it);
    if (it->key != added) give_up(it);
    it = next;
  }
}

FrameJoin::Pending::iterator FrameJoin::entry(const Key& key) {
  if (const auto it = pending_.find(key); it != pending_.end()) return it;
  std::optional<Pending::Entry> let_go;
  const auto it = pending_.entry(key, clock_(), let_go);
  if (let_go) {
    forget(let_go->key, let_go->value.parts);
    ++gave_up_;
  }
  ++frames_of_source_[std::get<0>(key)];
  return it;
}

std::optional<JoinedFrame> FrameJoin::complete_if_ready(Pending::iterator it) {
  Parts& p = it->value.parts;
  if (!p.frame || !p.shards.complete()) return std::nullopt;
  forget(it->key, p);
  JoinedFrame joined;
  joined.source_id = std::get<0>(it->key);
  joined.frame = std::move(*p.frame);
  joined.step_ns = p.shards.step_ns();
  joined.forecasts = p.shards.take();
  pending_.take(it);
  return joined;
}

std::optional<JoinedFrame> FrameJoin::add_agents(const std::string& source_id, core::Frame frame, PartRefusal& refusal) {
  refusal = PartRefusal::kNone;
  const Key key{source_id, frame.stamp_ns, frame.sequence};
  const auto it = entry(key);
  Parts& p = it->value.parts;
  if (p.frame) {
    refusal = PartRefusal::kDuplicate;
    return std::nullopt;
  }
  agents_ += frame.agents.size();
  p.frame = std::move(frame);
  keep_within_agent_budget(key);
  return complete_if_ready(it);
}

std::optional<JoinedFrame> FrameJoin::add_forecast(forecast::ForecastPart part, PartRefusal& refusal) {
  const Key key{part.source_id, part.stamp_ns, part.sequence};
  const auto it = entry(key);
  Parts& p = it->value.parts;
  const std::size_t before = p.shards.agents();
  refusal = p.shards.add(part);
  if (refusal != PartRefusal::kNone) return std::nullopt;
  agents_ += p.shards.agents() - before;
  keep_within_agent_budget(key);
  return complete_if_ready(it);
}

std::size_t FrameJoin::expire() {
  const auto due = pending_.take_due(clock_());
  for (const auto& e : due) forget(e.key, e.value.parts);
  gave_up_ += due.size();
  return due.size();
}

}  // namespace roadcast::autoware

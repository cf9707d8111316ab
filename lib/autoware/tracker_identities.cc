#include "autoware/tracker_identities.h"

namespace roadcast::autoware {

TrackerIdentities::TrackerIdentities(std::size_t max_waiting, std::int64_t max_wait_ns, core::ReceiverClock clock)
    : clock_(std::move(clock)), waiting_(max_waiting, max_wait_ns) {}

TrackerIdentities::Pending::iterator TrackerIdentities::entry(const Key& key) {
  std::optional<Pending::Entry> let_go;
  const auto it = waiting_.entry(key, clock_(), let_go);
  if (let_go) count_let_go(let_go->value.parts);
  return it;
}

std::optional<TrackerIdentities::Met> TrackerIdentities::add(const std::string& source_id, const TrackedFrame& tracked) {
  ByAgent by_agent;
  for (std::size_t i = 0; i < tracked.frame.agents.size(); ++i) by_agent[tracked.frame.agents[i].id] = tracked.identity[i];
  const auto it = entry({source_id, tracked.frame.stamp_ns});
  Waiting& w = it->value.parts;
  if (!w.frame) {
    w.identities = std::move(by_agent);  // a second message of one stamp replaces the first
    return std::nullopt;
  }
  Met met{std::move(*w.frame), std::move(by_agent)};
  waiting_.take(it);
  return met;
}

std::optional<TrackerIdentities::Met> TrackerIdentities::meet(JoinedFrame joined) {
  const auto it = entry({joined.source_id, joined.frame.stamp_ns});
  Waiting& w = it->value.parts;
  if (!w.identities) {
    if (w.frame) ++frames_given_up_;  // a second frame of one stamp: the later waits
    w.frame = std::move(joined);
    return std::nullopt;
  }
  Met met{std::move(joined), std::move(*w.identities)};
  waiting_.take(it);
  return met;
}

std::size_t TrackerIdentities::expire() {
  const auto due = waiting_.take_due(clock_());
  for (const auto& e : due) count_let_go(e.value.parts);
  return due.size();
}

}  // namespace roadcast::autoware

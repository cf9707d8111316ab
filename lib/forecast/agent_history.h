// The recent positions of every agent of one source, newest last: what trajectory predictors
// observe. Sized in time, not samples, so a source at any rate keeps the same span: each track
// covers history_ns with samples at least min_spacing_ns apart (the newest always kept); a
// sighting after a gap longer than max_gap_ns starts the track afresh, a shorter gap (a lost frame)
// does not. Bounded in agents too (the least recently seen forgotten first), and agents unseen
// for forget_after_ns are forgotten.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <unordered_map>

#include "core/frame.h"
#include "core/service_event.h"

namespace roadcast::forecast {

struct TrackSample {
  std::int64_t stamp_ns = 0;
  double x_m = 0.0;
  double y_m = 0.0;
};
// One agent's observed positions, oldest first: what the predictors read. Its container is the
// history's business; the rest of lib/ names it Track.
using Track = std::deque<TrackSample>;

struct AgentHistoryLimits {
  std::int64_t history_ns = 3'000'000'000;
  std::int64_t min_spacing_ns = 50'000'000;
  std::int64_t max_gap_ns = 500'000'000;
  std::int64_t forget_after_ns = 5'000'000'000;
  std::size_t max_agents = 20000;  // the agents of the frame in hand are always kept
};

class AgentHistory {
 public:
  explicit AgentHistory(AgentHistoryLimits limits);

  // Returns how many agents were forgotten at the max_agents cap (not those forgotten by time).
  std::size_t update(const core::Frame& frame);
  // The agent's samples, oldest first, no gap in them longer than max_gap_ns. Null when unknown.
  const Track* track(core::AgentId id) const;
  std::size_t agents() const { return tracks_.size(); }

 private:
  AgentHistoryLimits limits_;
  std::unordered_map<core::AgentId, Track> tracks_;
};

// history.update(frame), the agents it forgot at its cap told to `events` as kAgentEvicted.
void update_history(AgentHistory& history, const core::Frame& frame, const core::ServiceEventSink& events, const std::string& source_id);

}  // namespace roadcast::forecast

// The recent positions of every agent of one source, newest last: what trajectory predictors
// observe. Bounded in length per agent and in agents (the least recently seen forgotten first),
// and forgets agents unseen for a while.
#pragma once

#include <cstdint>
#include <deque>
#include <unordered_map>

#include "core/frame.h"

namespace roadcast::forecast {

struct TrackSample {
  std::int64_t stamp_ns = 0;
  double x_m = 0.0;
  double y_m = 0.0;
};

class AgentHistory {
 public:
  // max_agents: tracks kept at most; the agents of the frame in hand are always kept.
  AgentHistory(std::size_t max_samples, std::int64_t forget_after_ns, std::size_t max_agents);

  // Returns how many agents were forgotten at the max_agents cap (not those forgotten by time).
  std::size_t update(const core::Frame& frame);
  // The agent's samples, oldest first; only consecutive sightings (a gap over 1.5 steps of the
  // recent spacing starts the track afresh). Null when unknown.
  const std::deque<TrackSample>* track(core::AgentId id) const;
  std::size_t agents() const { return tracks_.size(); }

 private:
  std::size_t max_samples_;
  std::int64_t forget_after_ns_;
  std::size_t max_agents_;
  std::unordered_map<core::AgentId, std::deque<TrackSample>> tracks_;
};

}  // namespace roadcast::forecast

// Joins what roadcast-autoware needs of one frame, which arrives in parts on two topics and in any
// order: the frame's agents (rc/agents) and its trajectory forecasts (rc/trajectory_forecast, one
// part per trajectory worker, shard_index of shard_count). A frame is complete, and handed out
// once, when its agents and every shard are in. Parts are matched by (source_id, stamp_ns,
// sequence_number). State is bounded by count (max_pending frames in all: a further one gives up
// the oldest; max_agents in all their parts: past it the oldest others are given up, so a few
// huge frames cannot hold what many small ones would not) and by the adapter's own clock (a frame
// incomplete max_wait after its first part is given up), never by the stamps a source sends: the
// frames wait in core::PendingFrames, the shards in forecast::ShardSet.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "core/frame.h"
#include "core/pending_frames.h"
#include "core/receiver_clock.h"
#include "forecast/forecast_part.h"
#include "forecast/shard_set.h"
#include "forecast/trajectory_stage.h"

namespace roadcast::autoware {

struct JoinedFrame {
  std::string source_id;
  core::Frame frame;  // its agents
  std::int64_t step_ns = 0;
  std::vector<forecast::AgentForecast> forecasts;  // every shard's, in shard order
};

// Why a part was not taken: counted by the adapter (malformed_sample), the frame's other parts kept.
using forecast::PartRefusal;

class FrameJoin {
 public:
  FrameJoin(std::size_t max_pending, std::size_t max_agents, std::int64_t max_wait_ns, core::ReceiverClock clock = core::steady_now_ns);

  // The frame, when this part completes it.
  std::optional<JoinedFrame> add_agents(const std::string& source_id, core::Frame frame, PartRefusal& refusal);
  std::optional<JoinedFrame> add_forecast(forecast::ForecastPart part, PartRefusal& refusal);
  // Gives up the frames waiting for longer than max_wait; returns how many. The adds give up the
  // oldest beyond max_pending themselves; gave_up() counts both.
  std::size_t expire();
  std::uint64_t gave_up() const { return gave_up_; }
  std::size_t pending() const { return pending_.size(); }
  // The sources of the frames waiting, and the agents their parts hold (frames and forecasts).
  struct Held {
    std::size_t sources = 0;
    std::size_t agents = 0;
  };
  Held held() const { return {frames_of_source_.size(), agents_}; }

 private:
  using Key = std::tuple<std::string, std::int64_t, std::uint64_t>;
  struct Parts {
    std::optional<core::Frame> frame;
    forecast::ShardSet shards;
  };
  using Pending = core::PendingFrames<Key, Parts>;

  Pending::iterator entry(const Key& key);
  // Counts a frame's parts out of agents_ and its source's frames: every way a frame leaves.
  void forget(const Key& key, const Parts& parts);
  std::optional<JoinedFrame> complete_if_ready(Pending::iterator it);
  void give_up(Pending::iterator it);
  // Gives up the oldest frames other than `added`'s while the parts hold more than max_agents.
  void keep_within_agent_budget(const Key& added);
  static std::size_t agents_of(const Parts& p);

  std::size_t max_agents_;
  std::size_t agents_ = 0;                                         // in every part waiting
  std::unordered_map<std::string, std::size_t> frames_of_source_;  // of the frames waiting; no source at 0
  core::ReceiverClock clock_;
  Pending pending_;
  std::uint64_t gave_up_ = 0;
};

}  // namespace roadcast::autoware

// roadcast-view's frames: a source's frame arrives in parts on four topics and in any order: its
// agents (rc/agents), its DGG (rc/graph), its trajectory forecasts (rc/trajectory_forecast, one
// part per trajectory worker) and its behavior labels (rc/behavior). Parts are matched by
// (source_id, stamp_ns, sequence_number). A frame with its agents is shown once: when every part
// its source has been sending is in (a kind of part is expected when one came from the source
// within expect_window of the receiver's clock, so a pipeline without, say, roadcast-behavior
// shows frames without labels at once), when a later frame's agents arrive, or max_wait after its
// agents came; whatever is in by then is shown. State is bounded by count (max_sources, the least
// recently heard one evicted; max_pending frames per source, the oldest handed out or dropped) and
// by the receiver's clock (sources silent for idle_timeout forgotten; parts without agents dropped
// after max_wait), never by the stamps a source sends. Each source's frames wait in
// core::PendingFrames, their forecasts' shards in forecast::ShardSet, as roadcast-autoware's do.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "behavior/behavior_label.h"
#include "core/frame.h"
#include "core/pending_frames.h"
#include "core/receiver_clock.h"
#include "core/recency_map.h"
#include "forecast/forecast_part.h"
#include "forecast/shard_set.h"
#include "forecast/trajectory_stage.h"

namespace roadcast::view {

using Edge = std::pair<core::AgentId, core::AgentId>;

// One frame as shown: its agents and whatever of its other parts had come.
struct ViewFrame {
  std::string source_id;
  std::uint64_t sequence = 0;
  core::Frame frame;        // its agents
  std::vector<Edge> edges;  // the DGG's, by agent id
  bool has_graph = false;
  std::int64_t step_ns = 0;                        // of the forecasts
  std::vector<forecast::AgentForecast> forecasts;  // every shard's in, in shard order
  std::uint32_t forecast_shards_in = 0;
  std::uint32_t forecast_shard_count = 0;  // 0: no forecast came
  std::unordered_map<core::AgentId, behavior::BehaviorLabel> labels;
  bool has_labels = false;
  std::vector<core::AgentId> vanished;  // agents of the source's last frame shown that are not in this one
};

struct AssemblyLimits {
  std::size_t max_sources = 64;
  std::size_t max_pending = 8;                    // frames per source
  std::int64_t max_wait_ns = 500'000'000;         // after a frame's agents (or first part) came
  std::int64_t expect_window_ns = 2'000'000'000;  // a kind of part heard this recently is waited for
  std::int64_t idle_timeout_ns = 10'000'000'000;  // a source silent this long is forgotten
};

class SceneAssembly {
 public:
  explicit SceneAssembly(AssemblyLimits limits, core::ReceiverClock clock = core::steady_now_ns);

  // Each returns the frames it hands out, oldest first.
  std::vector<ViewFrame> add_agents(const std::string& source_id, std::uint64_t sequence, core::Frame frame);
  std::vector<ViewFrame> add_graph(const std::string& source_id, std::int64_t stamp_ns, std::uint64_t sequence, std::vector<Edge> edges);
  std::vector<ViewFrame> add_forecast(forecast::ForecastPart part);
  std::vector<ViewFrame> add_labels(const std::string& source_id, std::int64_t stamp_ns, std::uint64_t sequence,
                                    std::unordered_map<core::AgentId, behavior::BehaviorLabel> labels);
  // Hands out the frames that waited max_wait, drops parts that never got their agents, forgets
  // idle sources.
  std::vector<ViewFrame> expire();

  // What was left out, for the view's counters.
  struct Counts {
    std::uint64_t parts_dropped = 0;    // parts whose frame never got its agents, or came after it was shown
    std::uint64_t parts_refused = 0;    // a duplicate part, or shard counts or steps that disagree
    std::uint64_t sources_evicted = 0;  // at max_sources, or idle
  };
  const Counts& counts() const { return counts_; }
  std::size_t sources() const { return sources_.size(); }
  std::size_t pending_frames() const;

 private:
  using Key = std::pair<std::int64_t, std::uint64_t>;  // stamp_ns, sequence: a source's own frames
  struct Parts {
    std::optional<core::Frame> frame;
    ViewFrame view;  // the graph and the labels in so far
    forecast::ShardSet shards;
  };
  // A source's frames in the order their agents came (or their first part, while they have none).
  using Pending = core::PendingFrames<Key, Parts>;
  enum Kind { kGraph, kForecast, kLabels, kKinds };
  struct Source {
    explicit Source(const AssemblyLimits& limits) : pending(limits.max_pending, limits.max_wait_ns) {}
    std::int64_t last_arrival_ns = 0;
    std::int64_t last_part_ns[kKinds] = {};  // 0: never
    Pending pending;
    std::vector<core::AgentId> last_shown;  // ids of the last frame shown
    std::optional<Key> last_shown_key;
  };
  using Sources = core::RecencyMap<std::string, Source>;  // least recently heard first

  // A part of a kind other than agents: `take` stores it in its frame, or returns false to refuse it.
  template <typename Take>
  std::vector<ViewFrame> add_part(const std::string& source_id, const Key& key, Kind kind, Take&& take);
  Source& source_for(const std::string& source_id, std::int64_t now);
  // The frame of `key`, or end() when its frame is shown already (the part is dropped).
  Pending::iterator pending_for(Source& s, const std::string& source_id, const Key& key, std::int64_t now, std::vector<ViewFrame>& out);
  bool complete(const Source& s, const Parts& p, std::int64_t now) const;
  void hand_out(Source& s, Pending::Entry frame, std::vector<ViewFrame>& out);
  // A frame let go of without being complete: shown with what it has if its agents are in, else dropped.
  void let_go(Source& s, Pending::Entry frame, std::vector<ViewFrame>& out);
  void hand_out_if_complete(Source& s, Pending::iterator it, std::int64_t now, std::vector<ViewFrame>& out);

  AssemblyLimits limits_;
  core::ReceiverClock clock_;
  Sources sources_;
  Counts counts_;
};

}  // namespace roadcast::view

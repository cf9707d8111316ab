// Accumulated degrees of the paper's behavior rule, per source.
//
// theta_i: how many distinct neighbours agent i has had within mu since it appeared (each agent
// remembers at most max_remembered_neighbours of them, the most recently met). With
// count_only_slower (the paper's option) a neighbour j is counted only at a frame where it is
// within mu and slower than i; a neighbour whose speed is not yet known is counted later, once it
// is. Speeds come from the agents' velocities when the source has them, else from the agent's
// previous sighting.
//
// Two readings of theta' (per second, over a window of window_s):
//  - DISTINCT_NEIGHBOURS (the paper's text): change of theta_i over the window.
//  - WEIGHTED_DEGREE (the paper's public code): change of the weighted degree D(i,i) over the window.
// theta' is undefined until an agent has been seen for a whole window.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <unordered_map>
#include <vector>

#include "behavior_config.pb.h"
#include "core/frame.h"
#include "graph/traffic_graph.h"
#include "graph_config.pb.h"

namespace roadcast::graph {

using ThetaVariant = config::BehaviorConfig::ThetaVariant;

class AccumulatedDegreeTracker {
 public:
  // max_agents: agents tracked at most; beyond it the least recently seen are forgotten first
  // (the agents of the frame in hand are always kept).
  AccumulatedDegreeTracker(const config::DegreeConfig& config, std::size_t max_agents);

  // `graph` must be built from `frame` (same rows). Frames must come in increasing stamp order.
  // Returns how many agents were forgotten at the max_agents cap.
  std::size_t update(const core::Frame& frame, const TrafficGraph& graph);

  std::optional<double> theta(core::AgentId id) const;
  std::optional<double> theta_rate(core::AgentId id, ThetaVariant variant) const;
  std::size_t tracked_agents() const { return agents_.size(); }
  // The neighbours `id` remembers having met (at most max_remembered_neighbours).
  std::size_t remembered_neighbours(core::AgentId id) const;

 private:
  struct Sample {
    std::int64_t stamp_ns;
    double theta;
    double weighted_degree;
  };
  struct Met {
    core::AgentId id;
    std::int64_t last_met_ns;
  };
  struct AgentState {
    std::vector<Met> met;        // sorted by id: 16 bytes a neighbour
    std::uint64_t theta = 0;     // distinct neighbours counted; the remembered ones may be fewer
    std::deque<Sample> history;  // oldest first; the window plus one sample, thinned
    std::int64_t last_stamp_ns = 0;
    double last_x_m = 0, last_y_m = 0;
    std::optional<double> speed_mps;
  };

  // Remembers `other` as met at `stamp_ns`, counting it in theta if it was not remembered.
  void meet(AgentState& s, core::AgentId other, std::int64_t stamp_ns) const;

  // The window's samples are kept at least window / kSamplesPerWindow apart (50 ms for the default
  // 10 s): at most about that many per agent whatever the source's rate, and θ' at 10 Hz exactly
  // as without thinning.
  static constexpr std::int64_t kSamplesPerWindow = 200;

  config::DegreeConfig config_;
  std::int64_t window_ns_;
  std::int64_t forget_ns_;
  std::size_t max_agents_;
  std::size_t max_neighbours_;
  std::unordered_map<core::AgentId, AgentState> agents_;
};

}  // namespace roadcast::graph

// What a trajectory predictor is: from an agent's observed track, one or more trajectory modes,
// each with its probability and a bivariate Gaussian over the position at each future step, in
// the world frame. The services hold one behind this interface,
// so a learned model replaces the baseline without touching the DDS shell.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/agent.h"
#include "forecast/agent_history.h"
#include "forecast/gaussian_steps.h"

namespace roadcast::forecast {

struct TrajectoryRequest {
  std::int64_t step_ns = 100'000'000;  // forecast step length
  int steps = 30;                      // horizon in steps
  int modes = 0;                       // the most likely modes wanted at most; 0: all there are
  // Per track of the call, its agent's class, when the caller knows it (the trajectory stage from
  // its frame, the evaluation from its windows); empty: not known. A method for some classes only
  // reads it: the map-based method gives lane paths to vehicles alone.
  std::span<const core::AgentClass> classes = {};
};

struct TrajectoryMode {
  double probability = 1.0;
  GaussianSteps steps;
  // The last steps_past_lanes steps go on past the end of the map's lanes (the map-based method's
  // path where the lane graph ends before the horizon: straight on, at the same speed); the steps
  // before them follow the lanes. 0 for a mode that follows no map.
  std::size_t steps_past_lanes = 0;
};

// One agent's forecast, and the method that made it: the model's id, or the baseline that stood
// in for it (a track too short for the model). Modes are sorted by probability, most likely
// first; their probabilities sum to 1, or to less when the request asked for fewer modes than
// the method has (the rest is on the modes left out).
struct TrajectoryPrediction {
  std::vector<TrajectoryMode> modes;
  std::string method;
  const TrajectoryMode& most_likely() const { return modes.front(); }
};

// Which neighbours a predictor reads of an agent: the `count` nearest of those closer than
// radius_m at its last sample; none with a count of 0.
struct NeighbourReach {
  double radius_m = 0.0;
  std::size_t count = 0;
  bool reads() const { return count > 0; }
};

// Per track of a predict() call, the tracks of the agents around it (at least the predictor's
// neighbour_reach() of it, in any order), each ending at that track's last stamp; empty: no
// neighbours given, as for a predictor that reads none.
using NeighbourTracks = std::vector<std::vector<const Track*>>;

class TrajectoryPredictor {
 public:
  virtual ~TrajectoryPredictor() = default;
  // The configured method: every method its forecasts can name.
  virtual std::string method() const = 0;
  // Which neighbours of an agent the predictor reads; by default none.
  virtual NeighbourReach neighbour_reach() const { return {}; }
  // For each track its forecast, or nullopt when the track does not suffice. All agents of a frame
  // come in one call, so a learned model runs them through its network in one batched pass.
  // neighbours: empty, or one list per track.
  virtual std::vector<std::optional<TrajectoryPrediction>> predict(const std::vector<const Track*>& tracks,
                                                                   const TrajectoryRequest& request, const NeighbourTracks& neighbours) = 0;
};

}  // namespace roadcast::forecast

// Stream 1's lanes: what it reads of the map around an agent. The map-based method
// (lanes/map_based_predictor.h), run on the agent's observed positions alone, gives its candidate
// paths along the lanes it can follow or change into, most likely first; the lane_paths most
// likely of them enter stream 1, each as lane_points of its positions spread over the horizon
// (Stream1Geometry, lane_point_step) in the agent's frame, with a 1 (the slot holds a path) and
// the method's probability of it. Slots beyond the paths there are, and every slot of an agent
// off the map or not a vehicle (the method gives those constant velocity), stay zeros.
//
// Why the method's paths rather than the raw centerlines near the agent: they are already what a
// planner asks of the map (which lanes lie ahead, where they fork, which changes are allowed,
// how far the agent gets along them at its speed), ranked by the agent's own motion; what the
// network adds is where along and beside them the agent goes, and how likely each is.
#pragma once

#include <memory>

#include "inference/stream1_features.h"
#include "lanes/map_based_predictor.h"

namespace roadcast::inference {

class Stream1Lanes {
 public:
  Stream1Lanes(std::shared_ptr<const lanes::MapLanes> map, const lanes::MapBasedParameters& parameters);
  // observed_m: the positions `observation` was observed from (observe()), on the geometry's
  // step; vehicle: whether the agent follows the lanes (lanes::MapBasedPredictor::follows_lanes).
  // Writes observation.lanes.
  void add_to(Stream1Observation& observation, const Eigen::Matrix2Xd& observed_m, const Stream1Geometry& geometry, bool vehicle) const;

 private:
  lanes::MapBasedPredictor paths_;
};

}  // namespace roadcast::inference

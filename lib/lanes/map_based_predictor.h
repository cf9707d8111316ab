// Autoware's map-based prediction, as built by RoadCast: each agent's paths follow the lanes of the
// map.
//
// 1. Motion: velocity and heading from the last velocity_steps of the track; the acceleration
//    along the heading from a least-squares parabola through the last acceleration_steps + 1
//    positions, shrunk by its uncertainty against a prior of acceleration_sigma_mps2, at most
//    max_acceleration_mps2; below min_moving_speed_mps the agent stays where it stands (one mode).
// 2. Current lanelets: the road lanelets within search_radius_m whose direction at the agent is
//    within max_heading_difference_rad of its heading, and that it has not passed; each with the
//    likelihood exp(-(d / lateral_sigma_m)^2 / 2 - (heading difference / heading_sigma_rad)^2 / 2),
//    d its offset from the centerline; only those it is inside, when it is inside any. None:
//    constant velocity (off the map).
// 3. Reference paths: the lanelet sequences along successors within the reach (speed times the
//    horizon, plus reach_margin_m) from each current lanelet (lane follow), and from its left or
//    right neighbour where the bound between may be crossed (lane change).
// 4. Manoeuvre: the lateral speed off the current lanelet's centerline says a lane change is under
//    way when it would reach that side's bound within lane_change_detection_s.
// 5. Each path's mode: along it, the acceleration kept for acceleration_s and then the speed
//    reached (never backwards), the lateral offset brought onto its centerline by a
//    quintic (lanes/lateral_quintic.h) within lane_follow_join_s (lane follow) or lane_change_s (in
//    a lanelet wider than a lane, 2 x lane_half_width_m, onto the agent's own offset kept
//    lane_half_width_m inside its bounds);
//    probability the lanelet's likelihood times its sequence's share of the forks times the
//    manoeuvre's weight (lane follow 1; a lane change detected_lane_change_weight when detected on
//    its side, else undetected_lane_change_weight) times its agreement with the agent's own motion
//    (exp(-(e / motion_consistency_sigma_m)^2 / 2), e the distance at motion_consistency_s from
//    where its speed and turn rate take it), normalized over the max_modes most likely, of which
//    those below min_mode_probability are left out; a path within merge_distance_m of a likelier
//    one halfway and at the horizon is merged into it; the offset held bound_margin_m inside the
//    lanelets' bounds (or no nearer to them than the agent is); the spread isotropic,
//    sigma0_m + sigma_growth_mps x t. Where the lane graph ends before the horizon, a path goes on
//    straight, and its mode's steps_past_lanes says from where.
#pragma once

#include <memory>

#include "forecast/constant_velocity_predictor.h"
#include "forecast/trajectory_predictor.h"
#include "lanes/map_lanes.h"

namespace roadcast::lanes {

struct MapBasedParameters {
  int velocity_steps = 2;
  double min_moving_speed_mps = 0.5;
  double search_radius_m = 3.0;
  double max_heading_difference_rad = 0.785398;  // 45 degrees
  double lateral_sigma_m = 1.0;
  double heading_sigma_rad = 0.35;
  double reach_margin_m = 10.0;
  double lane_follow_join_s = 2.0;
  double lane_change_s = 3.0;
  double lane_change_detection_s = 2.0;
  double min_lateral_speed_mps = 0.2;
  double detected_lane_change_weight = 4.0;
  double undetected_lane_change_weight = 0.1;
  std::size_t max_modes = 6;
  double motion_consistency_s = 1.0;
  double motion_consistency_sigma_m = 2.0;
  double merge_distance_m = 1.0;
  double lane_half_width_m = 1.75;
  double bound_margin_m = 0.5;
  double min_mode_probability = 0.001;
  int acceleration_steps = 5;
  double acceleration_s = 2.0;
  double max_acceleration_mps2 = 3.0;
  double acceleration_sigma_mps2 = 0.5;
  double sigma0_m = 0.3;
  double sigma_growth_mps = 0.5;
};

class MapBasedPredictor : public forecast::TrajectoryPredictor {
 public:
  MapBasedPredictor(std::shared_ptr<const MapLanes> lanes, MapBasedParameters p);
  // Each forecast names the method that made it: map-based, or the constant-velocity baseline off the map.
  static constexpr const char* kMethod = "map-based";
  std::string method() const override { return std::string(kMethod) + " (" + off_map_.method() + " off the map)"; }
  std::vector<std::optional<forecast::TrajectoryPrediction>> predict(const std::vector<const forecast::Track*>& tracks,
                                                                     const forecast::TrajectoryRequest& request,
                                                                     const forecast::NeighbourTracks& neighbours) override;
  // A vehicle's forecast follows the lanes; any other agent's is constant velocity (pedestrians
  // and cyclists move off the lanes and across them). only_steps (ascending, below request.steps):
  // the method's modes hold just those of the request's steps, in that order, and the rest are not
  // worked out (stream 1's lanes read 10 of 30); empty: all of them. Off the map, every step.
  // steps_past_lanes counts the request's steps either way.
  std::optional<forecast::TrajectoryPrediction> predict_one(const forecast::Track& track, const forecast::TrajectoryRequest& request,
                                                            bool vehicle = true, const std::vector<std::size_t>& only_steps = {}) const;
  // Cars and trucks: the agents whose paths follow the lanes.
  static bool follows_lanes(core::AgentClass cls);

 private:
  std::shared_ptr<const MapLanes> lanes_;
  MapBasedParameters p_;
  forecast::ConstantVelocityPredictor off_map_;
};

}  // namespace roadcast::lanes

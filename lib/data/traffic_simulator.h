// Multi-lane traffic: IDM car following in each lane and MOBIL lane changes (Kesting, Treiber,
// Helbing 2007), with cars, trucks and cyclists of three driver styles. Deterministic from the seed.
//
// A lane change takes lane_change_duration_s laterally; meanwhile the vehicle occupies both lanes,
// so followers in either lane keep their distance to it. Cyclists ride a bike lane at the road's
// right edge and never change lanes; motor vehicles never enter it.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "core/frame.h"
#include "data/driver_style.h"
#include "data/idm.h"
#include "data/road_geometry.h"
#include "synthetic_config.pb.h"

namespace roadcast::data {

struct Vehicle {
  core::AgentId id = 0;
  core::AgentClass cls = core::AgentClass::kCar;
  DriverStyle style = DriverStyle::kNormal;
  IdmParameters idm;
  double politeness = 0.3;
  double change_threshold_mps2 = 0.2;
  bool changes_lanes = true;
  double length_m = 4.5;
  double width_m = 1.8;
  double s_m = 0.0;  // front bumper, along the road
  double v_mps = 0.0;
  double a_mps2 = 0.0;           // acceleration applied in the last step
  int lane = 0;                  // the lane it is in, or is changing into
  int from_lane = 0;             // == lane unless changing
  double change_progress = 1.0;  // 0..1 during a change
  double since_change_s = 1e9;

  bool changing() const { return from_lane != lane; }
  bool occupies(int l) const { return l == lane || l == from_lane; }
};

class TrafficSimulator {
 public:
  explicit TrafficSimulator(const config::SyntheticConfig& config);

  void step();  // advances by config.step_s
  double time_s() const { return time_s_; }
  const std::vector<Vehicle>& vehicles() const { return vehicles_; }
  const RoadGeometry& road() const { return road_; }
  // The current state as a frame (stamp = time since the end of warm-up).
  core::Frame frame(std::int64_t stamp_ns, std::uint64_t sequence) const;
  // Every vehicle that has existed, with its style (vehicles leave the straight road).
  const std::vector<std::pair<core::AgentId, DriverStyle>>& styles() const { return styles_; }

 private:
  Vehicle make_vehicle(core::AgentClass cls, DriverStyle style);
  std::vector<std::vector<int>> lane_occupants() const;
  // Leader (index, or -1) of position s in lane l among `occupants`, excluding vehicle `self`.
  int leader_in(const std::vector<int>& occupants, double s, int self) const;
  int follower_in(const std::vector<int>& occupants, double s, int self) const;
  double accel_behind(const Vehicle& me, int leader) const;
  void decide_lane_changes(std::vector<std::vector<int>>& occupants, std::vector<double>& accel);
  void spawn_on_straight_road();
  double lateral_m(const Vehicle& v) const;
  double lateral_rate_mps(const Vehicle& v) const;

  config::SyntheticConfig config_;
  RoadGeometry road_;
  std::mt19937_64 rng_;
  std::vector<Vehicle> vehicles_;
  std::vector<std::pair<core::AgentId, DriverStyle>> styles_;
  core::AgentId next_id_ = 1;
  double time_s_ = 0.0;
};

// Road length of a config: road_length_m, or agents / (lanes * density) when that is 0.
double synthetic_road_length_m(const config::SyntheticConfig& config);

}  // namespace roadcast::data

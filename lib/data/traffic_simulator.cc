#include "data/traffic_simulator.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace roadcast::data {
namespace {

constexpr double kSafeBrakingMps2 = 4.0;  // MOBIL: a change may not force a follower to brake harder
constexpr double kMinChangeGapM = 1.0;    // bumper-to-bumper room required on both sides
constexpr double kChangeCooldownS = 4.0;  // between two changes of one vehicle

double smoothstep(double p) { return p * p * (3.0 - 2.0 * p); }
double smoothstep_rate(double p) { return 6.0 * p * (1.0 - p); }

}  // namespace

double synthetic_road_length_m(const config::SyntheticConfig& c) {
  if (c.road_length_m() > 0) return c.road_length_m();
  if (!(c.density_per_km_lane() > 0)) throw std::invalid_argument("synthetic: density_per_km_lane must be positive");
  return 1000.0 * c.agents() / (c.lanes() * c.density_per_km_lane());
}

TrafficSimulator::TrafficSimulator(const config::SyntheticConfig& config)
    : config_(config), road_(config.road(), synthetic_road_length_m(config), config.lanes(), config.lane_width_m()), rng_(config.seed()) {
  if (config.lanes() < 1) throw std::invalid_argument("synthetic: lanes must be at least 1");
  if (config.agents() < 1) throw std::invalid_argument("synthetic: agents must be at least 1");
  if (!(config.step_s() > 0)) throw std::invalid_argument("synthetic: step_s must be positive");
  const int n = config.agents();
  // Exact shares of classes and styles, shuffled: every seed has the configured mix.
  std::vector<core::AgentClass> classes(n, core::AgentClass::kCar);
  const int trucks = static_cast<int>(std::lround(n * config.truck_fraction()));
  const int cyclists = static_cast<int>(std::lround(n * config.cyclist_fraction()));
  std::fill_n(classes.begin(), std::min(n, trucks), core::AgentClass::kTruck);
  std::fill_n(classes.begin() + std::min(n, trucks), std::clamp(cyclists, 0, n - std::min(n, trucks)), core::AgentClass::kCyclist);
  std::vector<DriverStyle> styles(n, DriverStyle::kNormal);
  const int aggressive = static_cast<int>(std::lround(n * config.aggressive_fraction()));
  const int conservative = static_cast<int>(std::lround(n * config.conservative_fraction()));
  std::fill_n(styles.begin(), std::min(n, aggressive), DriverStyle::kAggressive);
  std::fill_n(styles.begin() + std::min(n, aggressive), std::clamp(conservative, 0, n - std::min(n, aggressive)),
              DriverStyle::kConservative);
  std::shuffle(classes.begin(), classes.end(), rng_);
  std::shuffle(styles.begin(), styles.end(), rng_);

  // Lanes: cyclists on the bike lane, the others spread so every lane holds about n / lanes.
  std::vector<std::vector<int>> by_lane(config.lanes() + 1);
  for (int i = 0; i < n; ++i) {
    if (classes[i] == core::AgentClass::kCyclist) by_lane[road_.bike_lane()].push_back(i);
  }
  for (int i = 0; i < n; ++i) {
    if (classes[i] == core::AgentClass::kCyclist) continue;
    std::size_t fewest = 0;
    for (std::size_t l = 0; l < static_cast<std::size_t>(config.lanes()); ++l) {
      if (by_lane[l].size() < by_lane[fewest].size()) fewest = l;
    }
    by_lane[fewest].push_back(i);
  }
  std::uniform_real_distribution<double> jitter(-0.1, 0.1);
  for (int l = 0; l <= config.lanes(); ++l) {
    const auto& members = by_lane[l];
    const double spacing = road_.length_m() / std::max<std::size_t>(members.size(), 1);
    for (std::size_t k = 0; k < members.size(); ++k) {
      Vehicle v = make_vehicle(classes[members[k]], styles[members[k]]);
      v.lane = v.from_lane = l;
      v.s_m = (static_cast<double>(k) + 0.5 + jitter(rng_)) * spacing;
      v.v_mps = std::clamp((spacing - v.length_m - v.idm.min_gap_m) / (2.0 * v.idm.time_headway_s), 0.0, 0.7 * v.idm.desired_speed_mps);
      vehicles_.push_back(v);
    }
  }
  for (int i = 0; i < static_cast<int>(std::ceil(config.warmup_s() / config.step_s())); ++i) step();
  time_s_ = 0.0;
}

Vehicle TrafficSimulator::make_vehicle(core::AgentClass cls, DriverStyle style) {
  const config::DriverStyleParameters p = style_parameters(style, config_);
  std::uniform_real_distribution<double> spread(-config_.desired_speed_jitter(), config_.desired_speed_jitter());
  Vehicle v;
  v.id = next_id_++;
  v.cls = cls;
  v.style = style;
  double base_speed = config_.car_desired_speed_mps();
  double accel_factor = 1.0;
  switch (cls) {
    case core::AgentClass::kTruck:
      base_speed = config_.truck_desired_speed_mps();
      accel_factor = 0.6;
      v.length_m = 12.0;
      v.width_m = 2.5;
      break;
    case core::AgentClass::kCyclist:
      base_speed = config_.cyclist_desired_speed_mps();
      accel_factor = 0.7;
      v.length_m = 1.8;
      v.width_m = 0.7;
      v.changes_lanes = false;
      break;
    default:
      break;
  }
  v.idm.desired_speed_mps = base_speed * p.desired_speed_factor() * (1.0 + spread(rng_));
  v.idm.time_headway_s = p.time_headway_s();
  v.idm.max_accel_mps2 = p.max_accel_mps2() * accel_factor;
  v.idm.comfort_decel_mps2 = p.comfort_decel_mps2();
  v.idm.min_gap_m = p.min_gap_m();
  v.politeness = p.politeness();
  v.change_threshold_mps2 = p.change_threshold_mps2();
  styles_.emplace_back(v.id, style);
  return v;
}

std::vector<std::vector<int>> TrafficSimulator::lane_occupants() const {
  std::vector<std::vector<int>> occ(road_.lanes() + 1);
  for (int i = 0; i < static_cast<int>(vehicles_.size()); ++i) {
    const Vehicle& v = vehicles_[i];
    occ[v.lane].push_back(i);
    if (v.changing()) occ[v.from_lane].push_back(i);
  }
  for (auto& lane : occ) {
    std::sort(lane.begin(), lane.end(), [&](int a, int b) { return vehicles_[a].s_m < vehicles_[b].s_m; });
  }
  return occ;
}

// Occupant lists are sorted by s, so leader and follower are neighbours of s in the list (wrapping
// on a ring): O(log n) instead of a scan.
int TrafficSimulator::leader_in(const std::vector<int>& occ, double s, int self) const {
  auto it = std::upper_bound(occ.begin(), occ.end(), s, [&](double x, int j) { return x < vehicles_[j].s_m; });
  for (std::size_t tried = 0; tried < occ.size(); ++tried, ++it) {
    if (it == occ.end()) {
      if (!road_.ring()) return -1;
      it = occ.begin();
    }
    if (*it != self) return *it;
  }
  return -1;
}

// A vehicle level with s counts as a follower, so a lane change never lands alongside it.
int TrafficSimulator::follower_in(const std::vector<int>& occ, double s, int self) const {
  auto it = std::upper_bound(occ.begin(), occ.end(), s, [&](double x, int j) { return x < vehicles_[j].s_m; });
  for (std::size_t tried = 0; tried < occ.size(); ++tried) {
    if (it == occ.begin()) {
      if (!road_.ring()) return -1;
      it = occ.end();
    }
    --it;
    if (*it != self) return *it;
  }
  return -1;
}

double TrafficSimulator::accel_behind(const Vehicle& me, int leader) const {
  if (leader < 0) return idm_acceleration(me.idm, me.v_mps, kFreeRoad, 0.0);
  const Vehicle& l = vehicles_[leader];
  const double gap = road_.ahead_m(me.s_m, l.s_m) - l.length_m;
  return idm_acceleration(me.idm, me.v_mps, gap, me.v_mps - l.v_mps);
}

void TrafficSimulator::decide_lane_changes(std::vector<std::vector<int>>& occ, std::vector<double>& accel) {
  for (int i = 0; i < static_cast<int>(vehicles_.size()); ++i) {
    Vehicle& me = vehicles_[i];
    if (!me.changes_lanes || me.changing() || me.since_change_s < kChangeCooldownS) continue;
    const int old_follower = follower_in(occ[me.lane], me.s_m, i);
    const int old_leader = leader_in(occ[me.lane], me.s_m, i);
    double best_gain = 0.0;
    int best_lane = -1;
    for (const int target : {me.lane + 1, me.lane - 1}) {
      if (target < 0 || target >= road_.lanes()) continue;
      const int leader = leader_in(occ[target], me.s_m, i);
      const int follower = follower_in(occ[target], me.s_m, i);
      if (leader >= 0 && road_.ahead_m(me.s_m, vehicles_[leader].s_m) - vehicles_[leader].length_m < kMinChangeGapM) continue;
      if (follower >= 0 && road_.ahead_m(vehicles_[follower].s_m, me.s_m) - me.length_m < kMinChangeGapM) continue;
      // The changer keeps its own lane's leader in view until the change is done.
      const double mine_after = std::min(accel_behind(me, leader), accel[i]);
      double others = 0.0;
      if (follower >= 0) {
        const Vehicle& f = vehicles_[follower];
        const double gap = road_.ahead_m(f.s_m, me.s_m) - me.length_m;
        const double f_after = idm_acceleration(f.idm, f.v_mps, gap, f.v_mps - me.v_mps);
        if (f_after < -kSafeBrakingMps2) continue;
        others += f_after - accel_behind(f, leader);
      }
      if (old_follower >= 0) {
        const Vehicle& f = vehicles_[old_follower];
        others += accel_behind(f, old_leader) - accel_behind(f, i);
      }
      const double gain = accel_behind(me, leader) - accel[i] + me.politeness * others;
      if (mine_after < -kSafeBrakingMps2) continue;
      if (gain > me.change_threshold_mps2 && gain > best_gain) {
        best_gain = gain;
        best_lane = target;
      }
    }
    if (best_lane < 0) continue;
    me.from_lane = me.lane;
    me.lane = best_lane;
    me.change_progress = 0.0;
    me.since_change_s = 0.0;
    auto& lane = occ[best_lane];
    lane.insert(std::upper_bound(lane.begin(), lane.end(), i, [&](int a, int b) { return vehicles_[a].s_m < vehicles_[b].s_m; }), i);
  }
}

void TrafficSimulator::spawn_on_straight_road() {
  const auto occ = lane_occupants();
  std::uniform_real_distribution<double> u(0.0, 1.0);
  // At most one entry per lane and step, while the road holds fewer than the configured agents.
  for (int l = 0; l <= road_.lanes() && static_cast<int>(vehicles_.size()) < config_.agents(); ++l) {
    const bool bike = l == road_.bike_lane();
    const double r = u(rng_);
    // On the bike lane a cyclist enters at the cyclist share of the inflow.
    if (bike && r >= config_.cyclist_fraction()) continue;
    const core::AgentClass cls =
        bike ? core::AgentClass::kCyclist : (r < config_.truck_fraction() ? core::AgentClass::kTruck : core::AgentClass::kCar);
    const double rs = u(rng_);
    DriverStyle style = DriverStyle::kNormal;
    if (rs < config_.aggressive_fraction())
      style = DriverStyle::kAggressive;
    else if (rs < config_.aggressive_fraction() + config_.conservative_fraction())
      style = DriverStyle::kConservative;
    // The vehicle nearest the entry in this lane decides whether there is room.
    double speed = bike ? config_.cyclist_desired_speed_mps() : 0.7 * config_.car_desired_speed_mps();
    if (!occ[l].empty()) {
      const Vehicle& lead = vehicles_[occ[l].front()];
      const double gap = lead.s_m - lead.length_m;
      speed = std::min(speed, lead.v_mps);
      if (gap < 3.0 + speed * 2.5) continue;  // room for a full headway of the most cautious style
    }
    Vehicle v = make_vehicle(cls, style);
    v.lane = v.from_lane = l;
    v.s_m = 0.0;
    v.v_mps = std::min(speed, v.idm.desired_speed_mps);
    vehicles_.push_back(v);
  }
}

void TrafficSimulator::step() {
  const double dt = config_.step_s();
  auto occ = lane_occupants();
  std::vector<double> accel(vehicles_.size());
  for (int i = 0; i < static_cast<int>(vehicles_.size()); ++i) {
    const Vehicle& v = vehicles_[i];
    accel[i] = accel_behind(v, leader_in(occ[v.lane], v.s_m, i));
    if (v.changing()) accel[i] = std::min(accel[i], accel_behind(v, leader_in(occ[v.from_lane], v.s_m, i)));
  }
  decide_lane_changes(occ, accel);
  for (int i = 0; i < static_cast<int>(vehicles_.size()); ++i) {
    Vehicle& v = vehicles_[i];
    if (v.changing()) accel[i] = std::min(accel[i], accel_behind(v, leader_in(occ[v.lane], v.s_m, i)));
    double a = accel[i];
    double v_next = v.v_mps + a * dt;
    double ds = 0.5 * (v.v_mps + v_next) * dt;
    if (v_next < 0) {  // stops within the step
      ds = a < 0 ? -v.v_mps * v.v_mps / (2 * a) : 0.0;
      a = -v.v_mps / dt;
      v_next = 0.0;
    }
    v.a_mps2 = a;
    v.v_mps = v_next;
    v.s_m += ds;
    if (road_.ring()) v.s_m = std::fmod(v.s_m, road_.length_m());
    v.since_change_s += dt;
    if (v.changing()) {
      v.change_progress += dt / config_.lane_change_duration_s();
      if (v.change_progress >= 1.0) {
        v.change_progress = 1.0;
        v.from_lane = v.lane;
      }
    }
  }
  if (!road_.ring()) {
    vehicles_.erase(std::remove_if(vehicles_.begin(), vehicles_.end(), [&](const Vehicle& v) { return v.s_m > road_.length_m(); }),
                    vehicles_.end());
    spawn_on_straight_road();
  }
  time_s_ += dt;
}

double TrafficSimulator::lateral_m(const Vehicle& v) const {
  const double to = road_.lane_centre_m(v.lane);
  if (!v.changing()) return to;
  const double from = road_.lane_centre_m(v.from_lane);
  return from + (to - from) * smoothstep(v.change_progress);
}

double TrafficSimulator::lateral_rate_mps(const Vehicle& v) const {
  if (!v.changing()) return 0.0;
  return (road_.lane_centre_m(v.lane) - road_.lane_centre_m(v.from_lane)) * smoothstep_rate(v.change_progress) /
         config_.lane_change_duration_s();
}

core::Frame TrafficSimulator::frame(std::int64_t stamp_ns, std::uint64_t sequence) const {
  core::Frame f;
  f.stamp_ns = stamp_ns;
  f.sequence = sequence;
  f.agents.reserve(vehicles_.size());
  for (const Vehicle& v : vehicles_) {
    // Position of the vehicle's centre, half a length behind the front bumper.
    const WorldState w = road_.to_world(v.s_m - 0.5 * v.length_m, lateral_m(v), v.v_mps, lateral_rate_mps(v));
    core::Agent a;
    a.id = v.id;
    a.cls = v.cls;
    a.x_m = w.x_m;
    a.y_m = w.y_m;
    a.heading_rad = w.heading_rad;
    a.has_velocity = true;
    a.vx_mps = w.vx_mps;
    a.vy_mps = w.vy_mps;
    a.length_m = v.length_m;
    a.width_m = v.width_m;
    f.agents.push_back(a);
  }
  return f;
}

}  // namespace roadcast::data

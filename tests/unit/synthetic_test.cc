#include <algorithm>
#include <cmath>
#include <map>

#include <gtest/gtest.h>

#include "data/idm.h"
#include "data/synthetic_scene.h"
#include "data/traffic_simulator.h"

namespace roadcast::data {
namespace {

config::SyntheticConfig small(config::SyntheticConfig::RoadShape road = config::SyntheticConfig::RING) {
  config::SyntheticConfig c;
  c.set_road(road);
  c.set_agents(60);
  c.set_duration_s(20);
  c.set_warmup_s(10);
  return c;
}

TEST(Synthetic, SameSeedSameSceneOtherSeedOtherScene) {
  const SyntheticScene a = generate_synthetic_scene(small());
  const SyntheticScene b = generate_synthetic_scene(small());
  ASSERT_EQ(a.scene.frames.size(), b.scene.frames.size());
  for (std::size_t f = 0; f < a.scene.frames.size(); ++f) {
    ASSERT_EQ(a.scene.frames[f].agents.size(), b.scene.frames[f].agents.size());
    for (std::size_t i = 0; i < a.scene.frames[f].agents.size(); ++i) {
      ASSERT_EQ(a.scene.frames[f].agents[i].x_m, b.scene.frames[f].agents[i].x_m);
      ASSERT_EQ(a.scene.frames[f].agents[i].y_m, b.scene.frames[f].agents[i].y_m);
    }
  }
  EXPECT_EQ(a.styles, b.styles);
  config::SyntheticConfig other = small();
  other.set_seed(2);
  const SyntheticScene c = generate_synthetic_scene(other);
  EXPECT_NE(a.scene.frames.back().agents[0].x_m, c.scene.frames.back().agents[0].x_m);
}

TEST(Synthetic, SceneShapeAndMix) {
  const config::SyntheticConfig c = small();
  const SyntheticScene s = generate_synthetic_scene(c);
  EXPECT_EQ(s.scene.step_ns, 100'000'000);
  ASSERT_EQ(s.scene.frames.size(), 200u);
  EXPECT_EQ(s.scene.frames[5].index, 5);
  EXPECT_EQ(s.scene.frames[5].stamp_ns, 500'000'000);
  std::map<DriverStyle, int> styles;
  for (const auto& [id, st] : s.styles) ++styles[st];
  EXPECT_EQ(styles[DriverStyle::kAggressive], 15);
  EXPECT_EQ(styles[DriverStyle::kConservative], 15);
  EXPECT_EQ(styles[DriverStyle::kNormal], 30);
  std::map<core::AgentClass, int> classes;
  for (const auto& a : s.scene.frames[0].agents) ++classes[a.cls];
  EXPECT_EQ(classes[core::AgentClass::kTruck], 6);
  EXPECT_EQ(classes[core::AgentClass::kCyclist], 2);
}

// Drives the simulator and checks every step: no two vehicles sharing a lane overlap, speeds stay
// in [0, desired], accelerations within [-braking limit, max accel].
void check_physics(const config::SyntheticConfig& c, int steps) {
  TrafficSimulator sim(c);
  const double dt = c.step_s();
  std::map<core::AgentId, double> last_speed;
  for (int k = 0; k < steps; ++k) {
    sim.step();
    const auto& v = sim.vehicles();
    for (const Vehicle& a : v) {
      ASSERT_GE(a.v_mps, 0.0);
      ASSERT_LE(a.v_mps, a.idm.desired_speed_mps * 1.001) << "vehicle " << a.id;
      ASSERT_LE(a.a_mps2, a.idm.max_accel_mps2 + 1e-9);
      ASSERT_GE(a.a_mps2, -kMaxBrakingMps2 - 1e-9);
      const auto it = last_speed.find(a.id);
      if (it != last_speed.end()) {
        ASSERT_LE(std::abs(a.v_mps - it->second) / dt, kMaxBrakingMps2 + 1e-6);
      }
      last_speed[a.id] = a.v_mps;
    }
    for (int lane = 0; lane <= sim.road().lanes(); ++lane) {
      std::vector<const Vehicle*> in;
      for (const Vehicle& a : v) {
        if (a.occupies(lane)) in.push_back(&a);
      }
      std::sort(in.begin(), in.end(), [](auto* x, auto* y) { return x->s_m < y->s_m; });
      for (std::size_t i = 0; i < in.size(); ++i) {
        const Vehicle* follower = in[i];
        if (i + 1 == in.size() && !sim.road().ring()) break;
        const Vehicle* leader = in[(i + 1) % in.size()];
        if (leader == follower) break;
        const double gap = sim.road().ahead_m(follower->s_m, leader->s_m) - leader->length_m;
        ASSERT_GT(gap, 0.0) << "collision in lane " << lane << " at step " << k << ": " << follower->id << " into " << leader->id;
      }
    }
  }
}

TEST(Synthetic, RingIsPhysicallySane) { check_physics(small(), 600); }

TEST(Synthetic, DenseRingIsPhysicallySane) {
  config::SyntheticConfig c = small();
  c.set_density_per_km_lane(60);
  check_physics(c, 600);
}

TEST(Synthetic, StraightRoadAgentsLeaveAndEnter) {
  const config::SyntheticConfig c = small(config::SyntheticConfig::STRAIGHT);
  check_physics(c, 600);
  const SyntheticScene s = generate_synthetic_scene(c);
  const auto& first = s.scene.frames.front().agents;
  const auto& last = s.scene.frames.back().agents;
  EXPECT_GE(first.size(), 50u);
  EXPECT_LE(last.size(), 60u);
  core::AgentId max_first = 0, max_last = 0;
  for (const auto& a : first) max_first = std::max(max_first, a.id);
  for (const auto& a : last) max_last = std::max(max_last, a.id);
  EXPECT_GT(max_last, max_first) << "new agents entered";
  for (const auto& a : last) EXPECT_TRUE(s.styles.count(a.id));
}

TEST(Synthetic, ThousandAgents) {
  config::SyntheticConfig c;
  c.set_agents(1000);
  c.set_duration_s(2);
  c.set_warmup_s(5);
  const SyntheticScene s = generate_synthetic_scene(c);
  ASSERT_EQ(s.scene.frames.size(), 20u);
  EXPECT_EQ(s.scene.frames.back().agents.size(), 1000u);
}

TEST(Synthetic, AggressiveDriversAreFasterThanConservativeOnes) {
  config::SyntheticConfig c = small();
  c.set_duration_s(30);
  const SyntheticScene s = generate_synthetic_scene(c);
  std::map<DriverStyle, std::pair<double, int>> speed;
  for (const auto& f : s.scene.frames) {
    for (const auto& a : f.agents) {
      if (a.cls != core::AgentClass::kCar) continue;
      auto& e = speed[s.styles.at(a.id)];
      e.first += std::hypot(a.vx_mps, a.vy_mps);
      e.second += 1;
    }
  }
  const auto mean = [&](DriverStyle st) { return speed[st].first / speed[st].second; };
  EXPECT_GT(mean(DriverStyle::kAggressive), mean(DriverStyle::kNormal));
  EXPECT_GT(mean(DriverStyle::kNormal), mean(DriverStyle::kConservative));
}

TEST(Synthetic, InvalidConfigsAreErrors) {
  config::SyntheticConfig c;
  c.set_lanes(0);
  EXPECT_THROW(TrafficSimulator{c}, std::invalid_argument);
  config::SyntheticConfig d;
  d.set_density_per_km_lane(0);
  EXPECT_THROW(TrafficSimulator{d}, std::invalid_argument);
}

TEST(Idm, FreeRoadAndJam) {
  IdmParameters p;
  EXPECT_NEAR(idm_acceleration(p, 0.0, kFreeRoad, 0.0), p.max_accel_mps2, 1e-12);
  EXPECT_NEAR(idm_acceleration(p, p.desired_speed_mps, kFreeRoad, 0.0), 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(idm_acceleration(p, 20.0, 0.5, 10.0), -kMaxBrakingMps2);
  // At the equilibrium gap for a speed, a follower at its leader's speed neither speeds up nor brakes much.
  const double v = 15.0;
  const double s_eq = (p.min_gap_m + v * p.time_headway_s) / std::sqrt(1 - std::pow(v / p.desired_speed_mps, 4));
  EXPECT_NEAR(idm_acceleration(p, v, s_eq, 0.0), 0.0, 1e-9);
}

}  // namespace
}  // namespace roadcast::data

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "graph/accumulated_degree.h"
#include "graph/traffic_graph.h"

namespace roadcast::graph {
namespace {

constexpr std::int64_t kStepNs = 100'000'000;
constexpr std::size_t kNoCap = std::numeric_limits<std::size_t>::max();

core::Agent agent(core::AgentId id, double x, double y, double vx) {
  core::Agent a;
  a.id = id;
  a.x_m = x;
  a.y_m = y;
  a.has_velocity = true;
  a.vx_mps = vx;
  return a;
}

// Agent 1 drives at 10 m/s past three parked cars (ids 2..4) 30 m apart, one lane over.
core::Frame overtaking_frame(int k) {
  core::Frame f;
  f.stamp_ns = k * kStepNs;
  f.index = k;
  f.agents.push_back(agent(1, 1.0 * k, 0, 10.0));
  for (int j = 0; j < 3; ++j) f.agents.push_back(agent(2 + j, 20.0 + 30.0 * j, 3.5, 0.0));
  return f;
}

TEST(AccumulatedDegree, CountsDistinctNeighboursOnceAndTheirRate) {
  config::DegreeConfig c;
  c.set_window_s(5.0);
  AccumulatedDegreeTracker t(c, kNoCap);
  config::GraphConfig gc;
  for (int k = 0; k <= 100; ++k) {  // 10 s: x from 0 to 100 m
    const core::Frame f = overtaking_frame(k);
    t.update(f, build_traffic_graph(f, gc).value());
    if (k == 50) {
      // At x = 50 m it has passed within 10 m of the cars at 20 and 50 m.
      EXPECT_DOUBLE_EQ(*t.theta(1), 2.0);
    }
  }
  EXPECT_DOUBLE_EQ(*t.theta(1), 3.0) << "three distinct neighbours, each counted once";
  // The parked cars are slower than agent 1, never the other way round.
  EXPECT_DOUBLE_EQ(*t.theta(2), 0.0);
  // Over the last 5 s (x 50 -> 100 m) agent 1 met one new car: the one at 80 m.
  const auto rate = t.theta_rate(1, config::BehaviorConfig::DISTINCT_NEIGHBOURS);
  ASSERT_TRUE(rate);
  EXPECT_NEAR(*rate, 1.0 / 5.0, 1e-9);
}

TEST(AccumulatedDegree, WithoutTheSlowerRuleEveryoneCountsEachOther) {
  config::DegreeConfig c;
  c.set_count_only_slower(false);
  AccumulatedDegreeTracker t(c, kNoCap);
  config::GraphConfig gc;
  for (int k = 0; k <= 100; ++k) {
    const core::Frame f = overtaking_frame(k);
    t.update(f, build_traffic_graph(f, gc).value());
  }
  EXPECT_DOUBLE_EQ(*t.theta(1), 3.0);
  EXPECT_DOUBLE_EQ(*t.theta(2), 1.0);
}

TEST(AccumulatedDegree, SpeedsFromTheTrackWhenTheSourceHasNoVelocity) {
  config::DegreeConfig c;
  AccumulatedDegreeTracker t(c, kNoCap);
  config::GraphConfig gc;
  for (int k = 0; k <= 100; ++k) {
    core::Frame f = overtaking_frame(k);
    for (auto& a : f.agents) a.has_velocity = false;
    t.update(f, build_traffic_graph(f, gc).value());
  }
  EXPECT_DOUBLE_EQ(*t.theta(1), 3.0);
  EXPECT_DOUBLE_EQ(*t.theta(2), 0.0);
}

TEST(AccumulatedDegree, RateUndefinedUntilAWholeWindowWasSeen) {
  config::DegreeConfig c;
  c.set_window_s(3.0);
  AccumulatedDegreeTracker t(c, kNoCap);
  config::GraphConfig gc;
  for (int k = 0; k < 27; ++k) {  // 2.6 s seen
    const core::Frame f = overtaking_frame(k);
    t.update(f, build_traffic_graph(f, gc).value());
  }
  EXPECT_FALSE(t.theta_rate(1, config::BehaviorConfig::DISTINCT_NEIGHBOURS));
  const core::Frame f = overtaking_frame(30);
  t.update(f, build_traffic_graph(f, gc).value());
  EXPECT_TRUE(t.theta_rate(1, config::BehaviorConfig::DISTINCT_NEIGHBOURS));
  EXPECT_FALSE(t.theta(99));
}

TEST(AccumulatedDegree, WeightedDegreeVariantIsTheChangeOfD) {
  config::DegreeConfig c;
  c.set_window_s(1.0);
  AccumulatedDegreeTracker t(c, kNoCap);
  config::GraphConfig gc;
  // Two agents closing from 9 m to 4 m in 1 s.
  for (int k = 0; k <= 10; ++k) {
    core::Frame f;
    f.stamp_ns = k * kStepNs;
    f.agents = {agent(1, 0.5 * k, 0, 5.0), agent(2, 9.0, 0, 0.0)};
    t.update(f, build_traffic_graph(f, gc).value());
  }
  const auto rate = t.theta_rate(1, config::BehaviorConfig::WEIGHTED_DEGREE);
  ASSERT_TRUE(rate);
  EXPECT_NEAR(*rate, std::exp(-4.0) - std::exp(-9.0), 1e-12);
}

TEST(AccumulatedDegree, ForgetsAgentsGoneForLong) {
  config::DegreeConfig c;
  c.set_forget_after_s(1.0);
  AccumulatedDegreeTracker t(c, kNoCap);
  config::GraphConfig gc;
  core::Frame f = overtaking_frame(0);
  t.update(f, build_traffic_graph(f, gc).value());
  EXPECT_EQ(t.tracked_agents(), 4u);
  core::Frame later;
  later.stamp_ns = 50 * kStepNs;
  later.agents = {agent(9, 0, 0, 1.0)};
  t.update(later, build_traffic_graph(later, gc).value());
  EXPECT_EQ(t.tracked_agents(), 1u);
  EXPECT_THROW(t.update(f, build_traffic_graph(later, gc).value()), std::invalid_argument);
}

// A source that sends new ids every frame, its stamps creeping so that nothing is old enough to be
// forgotten by time: the cap holds, the least recently seen go first, this frame's agents stay.
TEST(AccumulatedDegree, CapsTrackedAgentsForgettingTheLeastRecentlySeen) {
  AccumulatedDegreeTracker t(config::DegreeConfig(), 50);
  config::GraphConfig gc;
  std::size_t evicted = 0;
  for (int k = 0; k < 100; ++k) {
    core::Frame f;
    f.stamp_ns = k;  // 1 ns apart: nothing is forgotten by time
    for (int j = 0; j < 20; ++j) f.agents.push_back(agent(static_cast<core::AgentId>(k * 20 + j), 100.0 * j, 0, 1.0));
    evicted += t.update(f, build_traffic_graph(f, gc).value());
    ASSERT_LE(t.tracked_agents(), 50u);
    for (const core::Agent& a : f.agents) ASSERT_TRUE(t.theta(a.id)) << "an agent of the frame in hand is kept";
  }
  EXPECT_EQ(evicted, 100u * 20u - 50u);
  EXPECT_TRUE(t.theta(99 * 20 + 5));
  EXPECT_TRUE(t.theta(98 * 20 + 5)) << "the 30 most recent of the frame before stay";
  EXPECT_FALSE(t.theta(0)) << "the oldest went first";
  core::Frame big;
  big.stamp_ns = 1000;
  for (int j = 0; j < 80; ++j) big.agents.push_back(agent(static_cast<core::AgentId>(100000 + j), 100.0 * j, 0, 1.0));
  t.update(big, build_traffic_graph(big, gc).value());
  EXPECT_EQ(t.tracked_agents(), 80u) << "a frame larger than the cap is kept whole, its predecessors forgotten";
}

// A writer that surrounds one agent with 50 new ids a frame: theta counts each once, while the
// agent remembers only its max_remembered_neighbours most recently met; one forgotten and met
// again counts again (the documented price of the bound).
TEST(AccumulatedDegree, RemembersAtMostItsCapOfNeighboursYetCountsEachNewOneOnce) {
  config::DegreeConfig dc;
  dc.set_count_only_slower(false);
  dc.set_max_remembered_neighbours(256);
  AccumulatedDegreeTracker t(dc, kNoCap);
  config::GraphConfig gc;
  auto ring = [](int k, core::AgentId first, int count) {
    core::Frame f;
    f.stamp_ns = k * kStepNs;
    f.agents.push_back(agent(1, 0, 0, 1.0));
    for (int j = 0; j < count; ++j) {
      const double a = 2 * M_PI * j / count;
      f.agents.push_back(agent(first + static_cast<core::AgentId>(j), 5 * std::cos(a), 5 * std::sin(a), 1.0));
    }
    return f;
  };
  for (int k = 0; k < 100; ++k) t.update(ring(k, 1000 + 50 * k, 50), build_traffic_graph(ring(k, 1000 + 50 * k, 50), gc).value());
  EXPECT_EQ(*t.theta(1), 5000.0);
  EXPECT_EQ(t.remembered_neighbours(1), 256u);
  const core::Frame again = ring(100, 1000 + 50 * 99, 50);  // the last frame's neighbours: remembered
  t.update(again, build_traffic_graph(again, gc).value());
  EXPECT_EQ(*t.theta(1), 5000.0);
  const core::Frame old = ring(101, 1000, 50);  // the first frame's: long forgotten by agent 1
  t.update(old, build_traffic_graph(old, gc).value());
  EXPECT_EQ(*t.theta(1), 5050.0);
  EXPECT_EQ(t.remembered_neighbours(1), 256u);
}

}  // namespace
}  // namespace roadcast::graph

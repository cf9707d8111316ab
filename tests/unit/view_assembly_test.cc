// roadcast-view's assembly of frames from their parts: shown once, complete or not, in the order
// their agents came; bounded by count and by the receiver's clock.
#include <gtest/gtest.h>

#include "view/scene_assembly.h"

namespace roadcast::view {
namespace {

struct Clock {
  std::int64_t now_ns = 1'000'000'000;
  core::ReceiverClock fn() {
    return [this] { return now_ns; };
  }
};

core::Frame frame_at(std::int64_t stamp_ns, std::vector<core::AgentId> ids) {
  core::Frame f;
  f.stamp_ns = stamp_ns;
  for (const auto id : ids) {
    core::Agent a;
    a.id = id;
    f.agents.push_back(a);
  }
  return f;
}

forecast::ForecastPart shard(std::int64_t stamp_ns, std::uint64_t seq, std::uint32_t index, std::uint32_t count) {
  forecast::AgentForecast a;
  a.id = index + 1;
  return {std::string(1, 's'), stamp_ns, seq, 100'000'000, index, count, {a}};
}

TEST(SceneAssembly, AFrameWaitsForThePartsItsSourceSendsInAnyOrderThenShowsOnce) {
  Clock clock;
  SceneAssembly a({}, clock.fn());
  // The first frame: nothing else heard from the source yet, so it shows at once.
  ASSERT_EQ(a.add_agents("s", 1, frame_at(100, {1, 2})).size(), 1u);
  EXPECT_TRUE(a.add_graph("s", 100, 1, {{1, 2}}).empty());  // its frame is shown: dropped
  EXPECT_TRUE(a.add_forecast(shard(100, 1, 0, 2)).empty());
  EXPECT_EQ(a.counts().parts_dropped, 2u);
  // Frame 2: graph and both forecast shards are now expected; parts before and after the agents.
  EXPECT_TRUE(a.add_forecast(shard(200, 2, 1, 2)).empty());
  EXPECT_TRUE(a.add_agents("s", 2, frame_at(200, {1, 2})).empty());
  EXPECT_TRUE(a.add_graph("s", 200, 2, {{1, 2}}).empty());
  const auto shown = a.add_forecast(shard(200, 2, 0, 2));
  ASSERT_EQ(shown.size(), 1u);
  EXPECT_EQ(shown[0].sequence, 2u);
  EXPECT_TRUE(shown[0].has_graph);
  EXPECT_EQ(shown[0].forecast_shards_in, 2u);
  ASSERT_EQ(shown[0].forecasts.size(), 2u);
  EXPECT_EQ(shown[0].forecasts[0].id, 1u);  // shard order
  EXPECT_FALSE(shown[0].has_labels);        // roadcast-behavior never spoke: not waited for
  EXPECT_EQ(a.pending_frames(), 0u);
}

TEST(SceneAssembly, ALaterFramesAgentsShowTheEarlierAsTheyAreAndAgentsGoneAreNamed) {
  Clock clock;
  SceneAssembly a({}, clock.fn());
  a.add_agents("s", 1, frame_at(100, {1, 2, 3}));
  a.add_graph("s", 100, 1, {});  // graphs are now expected
  EXPECT_TRUE(a.add_agents("s", 2, frame_at(200, {1, 2})).empty());
  const auto shown = a.add_agents("s", 3, frame_at(300, {2}));
  ASSERT_EQ(shown.size(), 1u);
  EXPECT_EQ(shown[0].sequence, 2u);
  EXPECT_FALSE(shown[0].has_graph);
  EXPECT_EQ(shown[0].vanished, std::vector<core::AgentId>{3});
  // Frame 3 waits max_wait on the view's clock, then shows without its graph.
  EXPECT_TRUE(a.expire().empty());
  clock.now_ns += AssemblyLimits{}.max_wait_ns;
  const auto expired = a.expire();
  ASSERT_EQ(expired.size(), 1u);
  EXPECT_EQ(expired[0].vanished, std::vector<core::AgentId>{1});
}

TEST(SceneAssembly, DuplicatesAndDisagreeingShardCountsOrStepsAreRefusedAndTheFrameKept) {
  Clock clock;
  SceneAssembly a({}, clock.fn());
  a.add_forecast(shard(50, 1, 0, 2));
  EXPECT_TRUE(a.add_forecast(shard(100, 2, 0, 2)).empty());
  EXPECT_TRUE(a.add_forecast(shard(100, 2, 0, 2)).empty());  // duplicate
  EXPECT_TRUE(a.add_forecast(shard(100, 2, 1, 3)).empty());  // another count
  auto other_step = shard(100, 2, 1, 2);
  other_step.step_ns *= 2;
  EXPECT_TRUE(a.add_forecast(other_step).empty());  // another step
  EXPECT_TRUE(a.add_agents("s", 2, frame_at(100, {1})).empty());
  EXPECT_TRUE(a.add_agents("s", 2, frame_at(100, {1})).empty());  // duplicate
  EXPECT_EQ(a.counts().parts_refused, 4u);
  const auto shown = a.add_forecast(shard(100, 2, 1, 2));
  ASSERT_EQ(shown.size(), 1u);
  EXPECT_EQ(shown[0].forecasts.size(), 2u);
}

TEST(SceneAssembly, StateIsBoundedByCountAndByTheViewsClockWhateverTheStamps) {
  Clock clock;
  AssemblyLimits limits;
  limits.max_sources = 2;
  limits.max_pending = 3;
  SceneAssembly a(limits, clock.fn());
  // Parts that never get their agents, stamps running backwards: at most max_pending kept.
  for (std::int64_t k = 0; k < 10; ++k) a.add_graph("s", -k, static_cast<std::uint64_t>(k), {});
  EXPECT_EQ(a.pending_frames(), 3u);
  EXPECT_EQ(a.counts().parts_dropped, 7u);
  clock.now_ns += limits.max_wait_ns;
  EXPECT_TRUE(a.expire().empty());
  EXPECT_EQ(a.pending_frames(), 0u);
  EXPECT_EQ(a.counts().parts_dropped, 10u);
  // "s", "a", then "b" and "c": each new one beyond two replaces the least recently heard.
  a.add_graph("a", 1, 1, {});
  clock.now_ns += 1;
  a.add_graph("b", 1, 1, {});
  clock.now_ns += 1;
  a.add_graph("c", 1, 1, {});
  EXPECT_EQ(a.sources(), 2u);
  EXPECT_EQ(a.counts().sources_evicted, 2u);
  // Silent sources are forgotten after idle_timeout.
  clock.now_ns += limits.idle_timeout_ns + 1;
  a.expire();
  EXPECT_EQ(a.sources(), 0u);
}

}  // namespace
}  // namespace roadcast::view

#include <chrono>
#include <map>

#include <gtest/gtest.h>

#include "graph/graph_stage.h"

namespace roadcast::graph {
namespace {

core::Frame frame(std::int64_t stamp_ns, std::uint64_t sequence, int agents, double spacing_m = 4.0) {
  core::Frame f;
  f.stamp_ns = stamp_ns;
  f.sequence = sequence;
  for (int i = 0; i < agents; ++i) {
    core::Agent a;
    a.id = static_cast<core::AgentId>(i + 1);
    a.x_m = spacing_m * i;
    f.agents.push_back(a);
  }
  return f;
}

TEST(GraphStage, SourcesKeepTheirOwnStateAndGapsCountAsMissed) {
  GraphStage stage{config::GraphServiceConfig()};
  core::Frame a0 = frame(100, 0, 3), b0 = frame(50, 0, 2), a3 = frame(400, 3, 3);
  EXPECT_TRUE(stage.process("a", a0).output);
  EXPECT_TRUE(stage.process("b", b0).output) << "an earlier stamp is fine on another source";
  const GraphStageResult r = stage.process("a", a3);
  ASSERT_TRUE(r.output);
  EXPECT_EQ(r.missed_frames, 2u);
  EXPECT_EQ(r.output->frame.graph.edges.size(), 3u) << "agents 4 m apart: 0-1, 1-2 and 0-2 (8 m)";
  EXPECT_EQ(stage.sources(), 2u);
  EXPECT_EQ(stage.tracked_agents(), 5u);
}

// 64 sources of 30 agents against a process budget of 100: never more than 100 held after a
// frame (besides the frame's own source), the least recently heard let go and counted.
TEST(GraphStage, TheProcessBudgetOfAgentsBoundsAllSourcesTogether) {
  config::GraphServiceConfig config;
  config.mutable_sources()->set_max_tracked_agents_total(100);
  std::map<core::ServiceEvent, std::uint64_t> events;
  GraphStage stage(config, [&](core::ServiceEvent e, const std::string&, std::uint64_t n) { events[e] += n; });
  for (int s = 0; s < 64; ++s) {
    core::Frame f = frame(100, 0, 30, 20.0);
    ASSERT_TRUE(stage.process("source-" + std::to_string(s), f).output);
    EXPECT_LE(stage.tracked_agents(), 100u);
  }
  EXPECT_EQ(stage.sources(), 3u);
  EXPECT_EQ(events[core::ServiceEvent::kSourceEvictedBudget], 61u);
  core::Frame again = frame(200, 1, 30, 20.0);
  EXPECT_EQ(stage.process("source-63", again).missed_frames, 0u) << "the newest source kept its state";
}

TEST(GraphStage, RefusalsLeaveStateAsItWasAndAreNotCountedAgainAsMissed) {
  config::GraphServiceConfig c;
  c.mutable_sources()->set_max_source_id_length(8);
  GraphStage stage{c};
  core::Frame f0 = frame(100, 0, 3), back = frame(50, 1, 3), empty = frame(200, 2, 0), f3 = frame(300, 3, 3);
  EXPECT_TRUE(stage.process("cam", f0).output);
  GraphStageResult r = stage.process("cam", back);
  EXPECT_FALSE(r.output);
  ASSERT_EQ(r.validation.rejections.size(), 1u);
  EXPECT_EQ(r.validation.rejections[0].reason, core::RejectReason::kStampNotIncreasing);
  r = stage.process("cam", empty);
  EXPECT_EQ(r.validation.rejections.at(0).reason, core::RejectReason::kEmptyFrame) << "services refuse empty frames";
  core::Frame named = frame(10, 0, 3);
  r = stage.process("a-very-long-source-name", named);
  EXPECT_EQ(r.validation.rejections.at(0).reason, core::RejectReason::kOversizedSourceId);
  EXPECT_EQ(stage.sources(), 1u);
  r = stage.process("cam", f3);
  EXPECT_TRUE(r.output) << "the next valid frame is still processed";
  EXPECT_EQ(r.missed_frames, 0u) << "frames 1 and 2 arrived and were refused: counted once, as refusals";
}

// The case: 3,000 agents within 8 m x 8 m would be 4.5 million edges (6.7 s and 719 MB
// before the limit). Refused at once, named, with the source's state untouched.
TEST(GraphStage, AFrameOverTheCostLimitIsRefusedQuicklyAndChangesNothing) {
  GraphStage stage{config::GraphServiceConfig()};
  core::Frame f0 = frame(100, 0, 5);
  ASSERT_TRUE(stage.process("s", f0).output);
  core::Frame crowd = frame(200, 1, 3000, 0.0);
  for (std::size_t i = 0; i < crowd.agents.size(); ++i) {
    crowd.agents[i].x_m = 8.0 * static_cast<double>(i % 61) / 60.0;
    crowd.agents[i].y_m = 8.0 * static_cast<double>(i / 61) / 50.0;
  }
  const auto start = std::chrono::steady_clock::now();
  const GraphStageResult r = stage.process("s", crowd);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  EXPECT_FALSE(r.output);
  ASSERT_EQ(r.validation.rejections.size(), 1u);
  EXPECT_EQ(r.validation.rejections[0].reason, core::RejectReason::kTooManyEdges);
  EXPECT_NE(r.validation.rejections[0].detail.find("max_edges"), std::string::npos) << r.validation.rejections[0].detail;
  EXPECT_LT(ms, 1000.0) << "refused before its edges are built (a generous bound: this is not a benchmark)";
  core::Frame f2 = frame(300, 2, 5);
  const GraphStageResult next = stage.process("s", f2);
  ASSERT_TRUE(next.output);
  EXPECT_EQ(next.missed_frames, 0u);
  EXPECT_EQ(stage.tracked_agents(), 5u) << "the refused frame's agents never entered the state";
}

TEST(GraphStage, ARestartedSourceIsResetNotRefused) {
  std::map<core::ServiceEvent, std::uint64_t> events;
  GraphStage stage(config::GraphServiceConfig(), [&](core::ServiceEvent e, const std::string&, std::uint64_t n) { events[e] += n; });
  // A recording replayed twice with its recorded stamps: the second run starts over.
  for (int run = 0; run < 2; ++run) {
    for (int k = 0; k < 40; ++k) {
      core::Frame f = frame(1'000'000'000 + k * 500'000'000LL, static_cast<std::uint64_t>(k), 4);
      ASSERT_TRUE(stage.process("replay", f).output) << "run " << run << " frame " << k;
    }
  }
  EXPECT_EQ(events[core::ServiceEvent::kSourceResetSequence], 1u);
  EXPECT_EQ(stage.sources(), 1u);
}

}  // namespace
}  // namespace roadcast::graph

#include <gtest/gtest.h>

#include "graph/graph_stage.h"

namespace roadcast::graph {
namespace {

core::Frame frame(std::int64_t stamp_ns, std::uint64_t sequence, int agents) {
  core::Frame f;
  f.stamp_ns = stamp_ns;
  f.sequence = sequence;
  for (int i = 0; i < agents; ++i) {
    core::Agent a;
    a.id = static_cast<core::AgentId>(i + 1);
    a.x_m = 4.0 * i;
    f.agents.push_back(a);
  }
  return f;
}

TEST(GraphStage, SourcesKeepTheirOwnStateAndGapsCountAsMissed) {
  GraphStage stage{config::GraphServiceConfig()};
  core::Frame a0 = frame(100, 0, 3), b0 = frame(50, 0, 2), a3 = frame(400, 3, 3);
  EXPECT_TRUE(stage.process("a", a0).graph);
  EXPECT_TRUE(stage.process("b", b0).graph) << "an earlier stamp is fine on another source";
  const GraphStageResult r = stage.process("a", a3);
  ASSERT_TRUE(r.graph);
  EXPECT_EQ(r.missed_frames, 2u);
  EXPECT_EQ(r.graph->graph.edges.size(), 3u) << "agents 4 m apart: 0-1, 1-2 and 0-2 (8 m)";
  EXPECT_EQ(stage.sources(), 2u);
}

TEST(GraphStage, RefusalsLeaveStateAsItWas) {
  config::GraphServiceConfig c;
  c.mutable_validation()->set_max_sources(1);
  c.mutable_validation()->set_max_source_id_length(8);
  GraphStage stage{c};
  core::Frame f0 = frame(100, 0, 3), back = frame(50, 1, 3), empty = frame(200, 2, 0), f3 = frame(300, 3, 3);
  EXPECT_TRUE(stage.process("cam", f0).graph);
  GraphStageResult r = stage.process("cam", back);
  EXPECT_FALSE(r.graph);
  ASSERT_EQ(r.validation.rejections.size(), 1u);
  EXPECT_EQ(r.validation.rejections[0].reason, core::RejectReason::kStampNotIncreasing);
  r = stage.process("cam", empty);
  EXPECT_EQ(r.validation.rejections.at(0).reason, core::RejectReason::kEmptyFrame) << "services refuse empty frames";
  core::Frame other = frame(10, 0, 3);
  r = stage.process("second", other);
  EXPECT_EQ(r.validation.rejections.at(0).reason, core::RejectReason::kTooManySources);
  core::Frame named = frame(10, 0, 3);
  r = stage.process("a-very-long-source-name", named);
  EXPECT_EQ(r.validation.rejections.at(0).reason, core::RejectReason::kOversizedSourceId);
  EXPECT_EQ(stage.sources(), 1u);
  r = stage.process("cam", f3);
  EXPECT_TRUE(r.graph) << "the next valid frame is still processed";
  EXPECT_EQ(r.missed_frames, 2u) << "refused frames count as missed from the graph's view";
}

}  // namespace
}  // namespace roadcast::graph

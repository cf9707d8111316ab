#include <cmath>

#include <gtest/gtest.h>

#include "core/frame_validator.h"
#include "core/scene.h"
#include "core/track.h"

namespace roadcast::core {
namespace {

Agent car(AgentId id, double x, double y) {
  Agent a;
  a.id = id;
  a.x_m = x;
  a.y_m = y;
  a.length_m = 4.5;
  a.width_m = 1.8;
  return a;
}

Frame frame_at(std::int64_t stamp_ns, std::vector<Agent> agents) {
  Frame f;
  f.stamp_ns = stamp_ns;
  f.agents = std::move(agents);
  return f;
}

TEST(AgentClass, NamesRoundTrip) {
  for (int i = 0; i < kAgentClassCount; ++i) {
    const auto c = static_cast<AgentClass>(i);
    EXPECT_EQ(agent_class_from_name(agent_class_name(c)), c);
  }
  EXPECT_FALSE(agent_class_from_name("spaceship"));
}

TEST(FrameValidator, KeepsValidAgentsAndDropsEachKindOfBadOne) {
  FrameValidator v;
  Agent nan_x = car(2, std::numeric_limits<double>::quiet_NaN(), 0);
  Agent far = car(3, 2e7, 0);
  Agent huge = car(4, 0, 0);
  huge.length_m = 80;
  Agent fast = car(5, 0, 0);
  fast.has_velocity = true;
  fast.vx_mps = 300;
  Agent bad_class = car(6, 0, 0);
  bad_class.cls = static_cast<AgentClass>(42);
  Agent inf_v = car(7, 0, 0);
  inf_v.has_velocity = true;
  inf_v.vy_mps = std::numeric_limits<double>::infinity();
  Frame f = frame_at(100, {car(1, 1, 1), nan_x, far, huge, fast, bad_class, inf_v, car(8, 5, 5)});
  const ValidationResult r = v.validate(f);
  ASSERT_TRUE(r.frame_accepted);
  ASSERT_EQ(f.agents.size(), 2u);
  EXPECT_EQ(f.agents[0].id, 1u);
  EXPECT_EQ(f.agents[1].id, 8u);
  EXPECT_EQ(v.counts().count(RejectReason::kNonFiniteValue), 2);
  EXPECT_EQ(v.counts().count(RejectReason::kAbsurdCoordinate), 1);
  EXPECT_EQ(v.counts().count(RejectReason::kAbsurdSize), 1);
  EXPECT_EQ(v.counts().count(RejectReason::kAbsurdVelocity), 1);
  EXPECT_EQ(v.counts().count(RejectReason::kUnknownClass), 1);
  EXPECT_EQ(v.counts().total(), 6);
  EXPECT_EQ(r.rejections.size(), 6u);
}

TEST(FrameValidator, DuplicateIdsRejectAllCopiesOnly) {
  FrameValidator v;
  Frame f = frame_at(1, {car(1, 0, 0), car(2, 1, 0), car(1, 2, 0), car(3, 3, 0)});
  v.validate(f);
  ASSERT_EQ(f.agents.size(), 2u);
  EXPECT_EQ(f.agents[0].id, 2u);
  EXPECT_EQ(f.agents[1].id, 3u);
  EXPECT_EQ(v.counts().count(RejectReason::kDuplicateId), 2);
}

TEST(FrameValidator, TooManyAgentsAndOptionalEmptyFrames) {
  ValidationLimits limits;
  limits.max_agents = 3;
  limits.reject_empty_frames = true;
  FrameValidator v(limits);
  Frame big = frame_at(1, {car(1, 0, 0), car(2, 0, 0), car(3, 0, 0), car(4, 0, 0)});
  Frame empty = frame_at(2, {});
  EXPECT_FALSE(v.validate(big).frame_accepted);
  EXPECT_FALSE(v.validate(empty).frame_accepted);
  EXPECT_EQ(v.counts().count(RejectReason::kTooManyAgents), 1);
  EXPECT_EQ(v.counts().count(RejectReason::kEmptyFrame), 1);
  FrameValidator lenient;
  Frame empty2 = frame_at(2, {});
  EXPECT_TRUE(lenient.validate(empty2).frame_accepted);
}

TEST(Scene, FrameAtFindsIndicesAndLeavesGaps) {
  Scene s;
  for (const std::int64_t i : {0, 1, 2, 5, 6}) {
    Frame f;
    f.index = i;
    s.frames.push_back(f);
  }
  EXPECT_NE(s.frame_at(5), nullptr);
  EXPECT_EQ(s.frame_at(5)->index, 5);
  EXPECT_EQ(s.frame_at(3), nullptr);
  EXPECT_EQ(s.frame_at(-1), nullptr);
  EXPECT_EQ(s.frame_at(7), nullptr);
}

TEST(Track, FollowsAgentsAcrossFramesInOrder) {
  Scene s;
  for (int i = 0; i < 3; ++i) {
    Frame f = frame_at(i * 100, {car(7, i, 0)});
    f.index = i;
    if (i != 1) f.agents.push_back(car(9, 0, i));
    s.frames.push_back(f);
  }
  const auto tracks = build_tracks(s);
  ASSERT_EQ(tracks.size(), 2u);
  ASSERT_EQ(tracks.at(7).points.size(), 3u);
  EXPECT_DOUBLE_EQ(tracks.at(7).points[2].agent.x_m, 2.0);
  ASSERT_EQ(tracks.at(9).points.size(), 2u);
  EXPECT_EQ(tracks.at(9).points[1].frame_index, 2);
}

}  // namespace
}  // namespace roadcast::core

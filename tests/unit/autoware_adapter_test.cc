// roadcast-autoware's processing: the join of a frame's agents and forecast shards (in any order,
// bounded by count and by the adapter's clock), the objects built from it in Autoware's terms, and
// everything left out counted.
#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "autoware/adapter_stage.h"
#include "autoware/frame_join.h"
#include "autoware/object_uuid.h"
#include "autoware/predicted_objects_builder.h"
#include "autoware/tracked_frame.h"
#include "autoware/tracker_identities.h"
#include "core/topic_names.h"

namespace roadcast::autoware {
namespace {

constexpr std::int64_t kMs = 1'000'000;

core::Frame frame(std::int64_t stamp_ns, std::uint64_t sequence, std::vector<core::Agent> agents) {
  core::Frame f;
  f.stamp_ns = stamp_ns;
  f.sequence = sequence;
  f.agents = std::move(agents);
  return f;
}

core::Agent agent(core::AgentId id, double x, double y, core::AgentClass cls = core::AgentClass::kCar) {
  core::Agent a;
  a.id = id;
  a.cls = cls;
  a.x_m = x;
  a.y_m = y;
  a.length_m = 4.5;
  a.width_m = 1.8;
  return a;
}

// One mode moving by (dx, dy) each step from (x, y).
forecast::TrajectoryMode mode(double probability, double x, double y, double dx, double dy, std::size_t steps) {
  forecast::TrajectoryMode m;
  m.probability = probability;
  m.steps = forecast::GaussianSteps(steps);
  for (std::size_t s = 0; s < steps; ++s) {
    m.steps.set(s, {x + dx * static_cast<double>(s + 1), y + dy * static_cast<double>(s + 1), 0.5, 0.5, 0.0});
  }
  return m;
}

forecast::ForecastPart part(const std::string& source, std::int64_t stamp_ns, std::uint64_t sequence, std::uint32_t shard_index,
                            std::uint32_t shard_count, std::vector<forecast::AgentForecast> agents) {
  forecast::ForecastPart p;
  p.source_id = source;
  p.stamp_ns = stamp_ns;
  p.sequence = sequence;
  p.step_ns = 100 * kMs;
  p.shard_index = shard_index;
  p.shard_count = shard_count;
  p.agents = std::move(agents);
  return p;
}

forecast::AgentForecast forecast_of(core::AgentId id, std::vector<forecast::TrajectoryMode> modes) {
  return {id, std::move(modes), "test"};
}

TEST(ObjectUuid, StablePerSourceAndAgentAndTheIdReadsBack) {
  const auto a = object_uuid("cam-front", 0x0102030405060708ULL);
  EXPECT_EQ(a, object_uuid("cam-front", 0x0102030405060708ULL));
  EXPECT_NE(a, object_uuid("cam-rear", 0x0102030405060708ULL));
  EXPECT_NE(a, object_uuid("cam-front", 0x0102030405060709ULL));
  for (int i = 0; i < 8; ++i) EXPECT_EQ(a[static_cast<std::size_t>(8 + i)], i + 1);
}

TEST(FrameJoin, AFrameIsHandedOutOnceItsAgentsAndEveryShardAreInInAnyOrder) {
  FrameJoin join(8, 1000, 1000 * kMs);
  PartRefusal refusal;
  EXPECT_FALSE(join.add_forecast(part("s", 100, 1, 1, 2, {forecast_of(2, {})}), refusal));
  EXPECT_FALSE(join.add_agents("s", frame(100, 1, {agent(1, 0, 0), agent(2, 5, 0)}), refusal));
  // The same stamp under another sequence number is another frame (a restarted source).
  EXPECT_FALSE(join.add_forecast(part("s", 100, 7, 0, 2, {forecast_of(1, {})}), refusal));
  const auto joined = join.add_forecast(part("s", 100, 1, 0, 2, {forecast_of(1, {})}), refusal);
  ASSERT_TRUE(joined);
  EXPECT_EQ(refusal, PartRefusal::kNone);
  EXPECT_EQ(joined->source_id, "s");
  EXPECT_EQ(joined->frame.agents.size(), 2u);
  ASSERT_EQ(joined->forecasts.size(), 2u);
  EXPECT_EQ(joined->forecasts[0].id, 1u);  // shard order
  EXPECT_EQ(joined->forecasts[1].id, 2u);
  EXPECT_EQ(joined->step_ns, 100 * kMs);
  EXPECT_EQ(join.pending(), 1u);  // sequence 7's part still waits
  EXPECT_EQ(join.gave_up(), 0u);
}

TEST(FrameJoin, ADuplicatePartOrADisagreeingShardCountIsRefusedAndTheFrameKept) {
  FrameJoin join(8, 1000, 1000 * kMs);
  PartRefusal refusal;
  join.add_forecast(part("s", 100, 1, 0, 2, {}), refusal);
  join.add_forecast(part("s", 100, 1, 0, 2, {}), refusal);
  EXPECT_EQ(refusal, PartRefusal::kDuplicate);
  join.add_forecast(part("s", 100, 1, 1, 3, {}), refusal);
  EXPECT_EQ(refusal, PartRefusal::kShardCountDiffers);
  join.add_agents("s", frame(100, 1, {}), refusal);
  EXPECT_EQ(refusal, PartRefusal::kNone);
  join.add_agents("s", frame(100, 1, {}), refusal);
  EXPECT_EQ(refusal, PartRefusal::kDuplicate);
  EXPECT_TRUE(join.add_forecast(part("s", 100, 1, 1, 2, {}), refusal));
}

TEST(FrameJoin, BoundedByCountAndByTheAdaptersClockNotBySourceStamps) {
  std::int64_t now = 0;
  FrameJoin join(3, 1000, 500 * kMs, [&] { return now; });
  PartRefusal refusal;
  for (std::uint64_t i = 0; i < 5; ++i) {
    now = static_cast<std::int64_t>(i) * kMs;
    // Stamps running backwards: the order of arrival decides which is oldest.
    join.add_agents("s", frame(1'000'000 - static_cast<std::int64_t>(i), i, {}), refusal);
  }
  EXPECT_EQ(join.pending(), 3u);
  EXPECT_EQ(join.gave_up(), 2u);
  // The first frame's forecast comes after its frame was given up: it waits anew, and the oldest
  // waiting (arrived at 2 ms) makes room.
  EXPECT_FALSE(join.add_forecast(part("s", 1'000'000, 0, 0, 1, {}), refusal));
  EXPECT_EQ(join.gave_up(), 3u);
  now = 503 * kMs;
  EXPECT_EQ(join.expire(), 1u);  // arrived at 3 ms, 500 ms ago; those of 4 ms have waited less
  EXPECT_EQ(join.pending(), 2u);
  now = 504 * kMs - 1;
  EXPECT_EQ(join.expire(), 0u);
  now = 504 * kMs;
  EXPECT_EQ(join.expire(), 2u);
  EXPECT_EQ(join.gave_up(), 6u);
  const auto held = join.held();
  EXPECT_EQ(held.sources, 0u);
}

TEST(FrameJoin, HeldCountsSourcesAndAgents) {
  FrameJoin join(8, 1000, 1000 * kMs);
  PartRefusal refusal;
  join.add_agents("a", frame(1, 1, {agent(1, 0, 0), agent(2, 0, 0)}), refusal);
  join.add_agents("a", frame(2, 2, {agent(1, 0, 0)}), refusal);
  join.add_forecast(part("b", 1, 1, 0, 2, {forecast_of(9, {})}), refusal);
  EXPECT_EQ(join.held().sources, 2u);
  EXPECT_EQ(join.held().agents, 4u);
}

// Past the agent budget the oldest other frames go, whichever part they wait for, so a few huge
// frames hold no more than many small ones; the frame that crossed it is kept, and completes.
TEST(FrameJoin, BoundedByTheAgentsItsPartsHold) {
  std::int64_t now = 0;
  FrameJoin join(8, 10, 1000 * kMs, [&] { return now; });
  PartRefusal refusal;
  auto agents = [](int n) {
    std::vector<core::Agent> v;
    for (int i = 0; i < n; ++i) v.push_back(agent(static_cast<core::AgentId>(i + 1), i, 0));
    return v;
  };
  auto forecasts = [](int n) {
    std::vector<forecast::AgentForecast> v;
    for (int i = 0; i < n; ++i) v.push_back(forecast_of(static_cast<core::AgentId>(i + 1), {}));
    return v;
  };
  join.add_agents("a", frame(1, 1, agents(4)), refusal);
  now = 1;
  join.add_forecast(part("b", 1, 1, 0, 2, forecasts(4)), refusal);
  EXPECT_EQ(join.held().agents, 8u);
  EXPECT_EQ(join.gave_up(), 0u);
  now = 2;
  join.add_agents("c", frame(1, 1, agents(6)), refusal);  // 14: a's frame, the oldest, goes
  EXPECT_EQ(join.gave_up(), 1u);
  EXPECT_EQ(join.pending(), 2u);
  EXPECT_EQ(join.held().agents, 10u);
  EXPECT_EQ(join.held().sources, 2u);  // b and c; a's one frame went
  now = 3;
  join.add_agents("b", frame(1, 1, agents(12)), refusal);  // 22: c's frame goes, and b's stays over the budget alone
  EXPECT_EQ(join.gave_up(), 2u);
  EXPECT_EQ(join.held().agents, 16u);
  EXPECT_EQ(join.held().sources, 1u);
  const auto joined = join.add_forecast(part("b", 1, 1, 1, 2, forecasts(8)), refusal);
  ASSERT_TRUE(joined);
  EXPECT_EQ(joined->frame.agents.size(), 12u);
  EXPECT_EQ(join.pending(), 0u);
  EXPECT_EQ(join.held().agents, 0u);
  EXPECT_EQ(join.held().sources, 0u);
}

config::AutowareAdapterConfig adapter_config() { return {}; }

TEST(PredictedObjectsBuilder, EachAgentAnObjectInAutowaresTerms) {
  JoinedFrame j;
  j.source_id = "s";
  core::Agent car = agent(7, 10, 20);
  car.heading_rad = std::numbers::pi / 2;
  car.has_velocity = true;
  car.vx_mps = 0.5;
  car.vy_mps = 5.0;
  core::Agent walker = agent(8, -3, 4, core::AgentClass::kPedestrian);
  j.frame = frame(1'700'000'000'250'000'000LL, 3, {car, walker, agent(9, 0, 0, core::AgentClass::kOther)});
  j.step_ns = 100 * kMs;
  j.forecasts = {forecast_of(7, {mode(0.75, 10, 20, 0, 1, 30), mode(0.25, 10, 20, -1, 0, 30)}),
                 forecast_of(8, {mode(1.0, -3, 4, 0.001, 0, 30)})};
  PredictedObjects out;
  BuildCounts counts;
  PredictedObjectsBuilder(adapter_config()).build(j, out, counts);
  EXPECT_EQ(out.stamp_ns, j.frame.stamp_ns);
  ASSERT_EQ(out.objects.size(), 3u);
  const PredictedObject& c = out.objects[0];
  EXPECT_EQ(c.uuid, object_uuid("s", 7));
  ASSERT_EQ(c.classification.size(), 1u);
  EXPECT_EQ(c.classification[0].label, static_cast<std::uint8_t>(ObjectLabel::kCar));
  EXPECT_FLOAT_EQ(c.classification[0].probability, 1.0F);
  EXPECT_FLOAT_EQ(c.existence_probability, 1.0F);
  EXPECT_DOUBLE_EQ(c.pose.x_m, 10);
  EXPECT_DOUBLE_EQ(c.pose.yaw_rad(), std::numbers::pi / 2);
  // Heading +y: forward is vy, left is -vx.
  EXPECT_NEAR(c.longitudinal_mps, 5.0, 1e-12);
  EXPECT_NEAR(c.lateral_mps, -0.5, 1e-12);
  EXPECT_EQ(c.twist_covariance[0], 0.0);
  EXPECT_EQ(c.shape.type, ObjectShape::kBoundingBox);
  EXPECT_DOUBLE_EQ(c.shape.x_m, 4.5);
  EXPECT_DOUBLE_EQ(c.shape.z_m, 1.5);
  ASSERT_EQ(c.paths.size(), 2u);
  const PredictedPath& p = c.paths[0];
  EXPECT_FLOAT_EQ(p.confidence, 0.75F);
  EXPECT_EQ(p.time_step_ns, 100 * kMs);
  ASSERT_EQ(p.poses.size(), 31u);  // the pose now, then 30 steps
  EXPECT_DOUBLE_EQ(p.poses[0].x_m, 10);
  EXPECT_DOUBLE_EQ(p.poses[0].y_m, 20);
  EXPECT_DOUBLE_EQ(p.poses[30].y_m, 50);
  EXPECT_NEAR(p.poses[5].yaw_rad(), std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(std::abs(c.paths[1].poses[5].yaw_rad()), std::numbers::pi, 1e-12);  // the second mode turns west
  const PredictedObject& w = out.objects[1];
  EXPECT_EQ(w.classification.at(0).label, static_cast<std::uint8_t>(ObjectLabel::kPedestrian));
  EXPECT_DOUBLE_EQ(w.shape.z_m, 1.7);
  // Not measured: zero, with a variance that says unknown.
  EXPECT_EQ(w.longitudinal_mps, 0.0);
  EXPECT_DOUBLE_EQ(w.twist_covariance[0], 900.0);
  EXPECT_DOUBLE_EQ(w.twist_covariance[7], 900.0);
  // Steps of 1 mm (below min_heading_step_m) keep the heading it had.
  ASSERT_EQ(w.paths.size(), 1u);
  EXPECT_EQ(w.paths[0].poses[10].yaw_rad(), 0.0);
  const PredictedObject& other = out.objects[2];
  EXPECT_EQ(other.classification.at(0).label, static_cast<std::uint8_t>(ObjectLabel::kUnknown));
  // No forecast: one path all the same, as Autoware gives every object one; standing, unmeasured.
  ASSERT_EQ(other.paths.size(), 1u);
  EXPECT_FLOAT_EQ(other.paths[0].confidence, 1.0F);
  ASSERT_EQ(other.paths[0].poses.size(), 31u) << "constant_velocity_horizon_s, 3 s, at the forecast's step";
  EXPECT_DOUBLE_EQ(other.paths[0].poses[30].x_m, 0.0);
  EXPECT_EQ(counts.paths_constant_velocity, 1u);
  EXPECT_EQ(counts.forecasts_without_agent + counts.modes_beyond_bound + counts.paths_cut + counts.modes_not_finite + counts.modes_absurd,
            0u);
}

// An agent's first frame has no forecast yet (stream 1 needs two samples): its object still has a
// path, on at its measured velocity, over the configured horizon.
TEST(PredictedObjectsBuilder, AnAgentWithoutAForecastGetsAConstantVelocityPath) {
  JoinedFrame j;
  j.source_id = "s";
  core::Agent moving = agent(1, 10, 20);
  moving.has_velocity = true;
  moving.vx_mps = 2.0;
  moving.vy_mps = -1.0;
  j.frame = frame(0, 0, {moving});
  j.step_ns = 200 * kMs;
  config::AutowareAdapterConfig c;
  c.set_constant_velocity_horizon_s(2.0);
  PredictedObjects out;
  BuildCounts counts;
  PredictedObjectsBuilder(c).build(j, out, counts);
  ASSERT_EQ(out.objects.size(), 1u);
  ASSERT_EQ(out.objects[0].paths.size(), 1u);
  const PredictedPath& path = out.objects[0].paths[0];
  EXPECT_EQ(path.time_step_ns, 200 * kMs);
  ASSERT_EQ(path.poses.size(), 11u);  // now, then 10 steps of 0.2 s
  EXPECT_DOUBLE_EQ(path.poses[0].x_m, 10.0);
  EXPECT_NEAR(path.poses[10].x_m, 14.0, 1e-12);
  EXPECT_NEAR(path.poses[10].y_m, 18.0, 1e-12);
  EXPECT_EQ(counts.paths_constant_velocity, 1u);
}

// A map-based path ends where the map's lanes end, as Autoware's node ends it with its reference
// path; one already at their end keeps its first step.
TEST(PredictedObjectsBuilder, APathEndsWhereTheLanesEnd) {
  JoinedFrame j;
  j.source_id = "s";
  j.frame = frame(0, 0, {agent(1, 0, 0)});
  j.step_ns = 100 * kMs;
  forecast::TrajectoryMode past_end = mode(0.5, 0, 0, 1, 0, 30), at_end = mode(0.3, 0, 0, 0, 1, 30), on = mode(0.2, 0, 0, -1, 0, 30);
  past_end.steps_past_lanes = 12;
  at_end.steps_past_lanes = 30;
  j.forecasts = {forecast_of(1, {past_end, at_end, on})};
  PredictedObjects out;
  BuildCounts counts;
  PredictedObjectsBuilder(adapter_config()).build(j, out, counts);
  ASSERT_EQ(out.objects.size(), 1u);
  const std::vector<PredictedPath>& paths = out.objects[0].paths;
  ASSERT_EQ(paths.size(), 3u);
  ASSERT_EQ(paths[0].poses.size(), 19u);  // now, then the 18 steps on the lanes
  EXPECT_DOUBLE_EQ(paths[0].poses[18].x_m, 18.0);
  ASSERT_EQ(paths[1].poses.size(), 2u);
  EXPECT_DOUBLE_EQ(paths[1].poses[1].y_m, 1.0);
  EXPECT_EQ(paths[2].poses.size(), 31u);
}

TEST(PredictedObjectsBuilder, WhatAutowaresBoundsOrNonFiniteValuesLeaveOutIsCounted) {
  JoinedFrame j;
  j.source_id = "s";
  j.frame = frame(0, 0, {agent(1, 0, 0)});
  j.step_ns = 100 * kMs;
  std::vector<forecast::TrajectoryMode> modes;
  for (int m = 0; m < 12; ++m) modes.push_back(mode(1.0 / 12, 0, 0, 1, static_cast<double>(m), 150));
  modes[3].steps.set(40, {std::numeric_limits<double>::quiet_NaN(), 0, 1, 1, 0});
  // Finite, but so far out that a step between two means would overflow (found by the fuzzer).
  modes[5].steps.set(60, {1e308, -1e308, 1, 1, 0});
  j.forecasts = {forecast_of(1, modes), forecast_of(99, {mode(1, 0, 0, 1, 0, 3)})};
  PredictedObjects out;
  BuildCounts counts;
  PredictedObjectsBuilder(adapter_config()).build(j, out, counts);
  ASSERT_EQ(out.objects.size(), 1u);
  EXPECT_EQ(out.objects[0].paths.size(), 10u);  // 10 plausible modes kept
  EXPECT_EQ(counts.modes_not_finite, 1u);
  EXPECT_EQ(counts.modes_absurd, 1u);
  EXPECT_EQ(counts.modes_beyond_bound, 0u);
  EXPECT_EQ(counts.paths_cut, 10u);
  for (const PredictedPath& p : out.objects[0].paths) {
    for (const PlanarPose& pose : p.poses) EXPECT_NEAR(pose.cos_yaw * pose.cos_yaw + pose.sin_yaw * pose.sin_yaw, 1.0, 1e-12);
  }
  EXPECT_EQ(out.objects[0].paths[0].poses.size(), kMaxPathPoses);
  EXPECT_EQ(counts.forecasts_without_agent, 1u);
}

TEST(AdapterStage, BadInputIsRefusedAndCountedAndTheRestPublished) {
  std::int64_t now = 0;
  std::vector<std::pair<core::ServiceEvent, std::uint64_t>> events;
  config::AutowareAdapterConfig config;
  config.set_max_wait_s(0.5);
  config.mutable_validation()->set_max_agents(3);
  AdapterStage stage(
      config, [&](core::ServiceEvent e, const std::string&, std::uint64_t n) { events.emplace_back(e, n); }, [&] { return now; });
  // A source id beyond the limit: refused whole.
  auto r = stage.add_agents(std::string(65, 'x'), frame(1, 1, {agent(1, 0, 0)}));
  EXPECT_FALSE(r.validation.frame_accepted);
  EXPECT_EQ(r.validation.rejections.at(0).reason, core::RejectReason::kOversizedSourceId);
  // A forecast of more agents than validation.max_agents: refused whole.
  r = stage.add_forecast(part("s", 1, 1, 0, 1, {forecast_of(1, {}), forecast_of(2, {}), forecast_of(3, {}), forecast_of(4, {})}));
  EXPECT_EQ(r.validation.rejections.at(0).reason, core::RejectReason::kTooManyAgents);
  // An agent with a NaN position is dropped by the validator; its neighbour is published.
  r = stage.add_agents("s", frame(1, 1, {agent(1, 0, 0), agent(2, std::nan(""), 0)}));
  EXPECT_TRUE(r.validation.frame_accepted);
  EXPECT_EQ(r.validation.rejections.at(0).reason, core::RejectReason::kNonFiniteValue);
  EXPECT_FALSE(r.output);
  r = stage.add_forecast(part("s", 1, 1, 0, 1, {forecast_of(1, {mode(1, 0, 0, 1, 0, 30)}), forecast_of(2, {mode(1, 0, 0, 1, 0, 30)})}));
  ASSERT_TRUE(r.output);
  ASSERT_EQ(r.output->objects.size(), 1u);
  EXPECT_EQ(r.output->objects[0].paths.size(), 1u);
  // The forecast of the dropped agent has no object to go to: counted as malformed.
  ASSERT_EQ(r.validation.rejections.size(), 1u);
  EXPECT_EQ(r.validation.rejections[0].reason, core::RejectReason::kMalformedSample);
  // A frame whose forecast never comes is given up after max_wait on the adapter's clock.
  stage.add_agents("s", frame(2, 2, {agent(1, 0, 0)}));
  EXPECT_EQ(stage.pending_frames(), 1u);
  now = 400 * kMs;
  stage.expire();
  EXPECT_EQ(stage.pending_frames(), 1u);
  now = 501 * kMs;
  stage.expire();
  EXPECT_EQ(stage.pending_frames(), 0u);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].first, core::ServiceEvent::kFrameGivenUp);
  EXPECT_EQ(events[0].second, 1u);
}

TEST(AdapterStage, AModeFarBeyondTheMapIsRefusedAsAbsurdAndTheOthersPublished) {
  AdapterStage stage(config::AutowareAdapterConfig(), [](core::ServiceEvent, const std::string&, std::uint64_t) {});
  stage.add_agents("s", frame(1, 1, {agent(1, 0, 0)}));
  const auto r = stage.add_forecast(part("s", 1, 1, 0, 1, {forecast_of(1, {mode(0.5, 0, 0, 1, 0, 30), mode(0.5, 0, 0, 1e9, 0, 30)})}));
  ASSERT_TRUE(r.output);
  EXPECT_EQ(r.output->objects.at(0).paths.size(), 1u);
  ASSERT_EQ(r.validation.rejections.size(), 1u);
  EXPECT_EQ(r.validation.rejections[0].reason, core::RejectReason::kAbsurdCoordinate);
}

// What Autoware's types cannot carry is refused and counted, never wrapped or passed on: a
// confidence of 1e300, a time_step of 0 or of minus a second, the last shard's step for all, a
// stamp past int32 seconds, four billion shards.
TEST(AdapterStage, FieldsAutowaresTypesCannotCarryAreRefusedAndCounted) {
  AdapterStage stage(config::AutowareAdapterConfig(), [](core::ServiceEvent, const std::string&, std::uint64_t) {});
  auto refused = [](const AdapterStage::Result& r, const std::string& detail) {
    return !r.validation.rejections.empty() && r.validation.rejections[0].reason == core::RejectReason::kMalformedSample &&
           r.validation.rejections[0].detail.find(detail) != std::string::npos;
  };
  // A probability outside [0, 1]: that mode left out, the agent's other mode published.
  stage.add_agents("s", frame(1, 1, {agent(1, 0, 0)}));
  auto r = stage.add_forecast(
      part("s", 1, 1, 0, 1, {forecast_of(1, {mode(1e300, 0, 0, 1, 0, 30), mode(-0.1, 0, 0, 1, 0, 30), mode(0.4, 0, 0, 1, 0, 30)})}));
  ASSERT_TRUE(r.output);
  ASSERT_EQ(r.output->objects.at(0).paths.size(), 1u);
  EXPECT_FLOAT_EQ(r.output->objects[0].paths[0].confidence, 0.4f);
  EXPECT_TRUE(refused(r, "2 forecast modes with a probability outside [0, 1]"));
  // Steps of 0, below 0 or over 60 s: the part refused whole.
  for (std::int64_t step_ns : {std::int64_t{0}, std::int64_t{-1'000'000'000}, std::int64_t{60'000'000'001}}) {
    auto p = part("s", 2, 2, 0, 1, {forecast_of(1, {mode(1, 0, 0, 1, 0, 30)})});
    p.step_ns = step_ns;
    EXPECT_TRUE(refused(stage.add_forecast(p), "step_ns")) << step_ns;
  }
  // A frame's shards with different steps: the later one refused, the frame kept for a right one.
  stage.add_agents("s", frame(3, 3, {agent(1, 0, 0), agent(2, 50, 0)}));
  stage.add_forecast(part("s", 3, 3, 0, 2, {forecast_of(1, {mode(1, 0, 0, 1, 0, 30)})}));
  auto other_step = part("s", 3, 3, 1, 2, {forecast_of(2, {mode(1, 50, 0, 1, 0, 30)})});
  other_step.step_ns = 200 * kMs;
  EXPECT_TRUE(refused(stage.add_forecast(other_step), "step_ns differs"));
  r = stage.add_forecast(part("s", 3, 3, 1, 2, {forecast_of(2, {mode(1, 50, 0, 1, 0, 30)})}));
  ASSERT_TRUE(r.output);
  EXPECT_EQ(r.output->objects.size(), 2u);
  EXPECT_EQ(r.output->objects[1].paths.at(0).time_step_ns, 100 * kMs);
  // A stamp builtin_interfaces/Time's int32 seconds cannot carry, on either topic.
  const std::int64_t past_2038_ns = std::int64_t{2'147'483'648} * 1'000'000'000;
  EXPECT_TRUE(refused(stage.add_agents("s", frame(past_2038_ns, 4, {agent(1, 0, 0)})), "int32 seconds"));
  EXPECT_TRUE(refused(stage.add_agents("t", frame(-1, 4, {agent(1, 0, 0)})), "int32 seconds"));
  EXPECT_TRUE(refused(stage.add_forecast(part("s", past_2038_ns, 4, 0, 1, {})), "int32 seconds"));
  // More shards than the trajectory workers can be.
  EXPECT_TRUE(refused(stage.add_forecast(part("s", 5, 5, 0, 4'294'967'295u, {})), "shard_count 4294967295"));
  EXPECT_TRUE(refused(stage.add_forecast(part("s", 5, 5, 0, 1025, {})), "shard_count 1025"));
  EXPECT_EQ(stage.pending_frames(), 0u) << "no refused part waits";
}

TrackedObject tracked_object(std::uint8_t uuid_byte, double x_m) {
  TrackedObject o;
  o.uuid.fill(uuid_byte);
  o.existence_probability = 0.625F;
  o.classification = {{3, 0.5F}, {2, 0.25F}};  // BUS, TRUCK
  o.x_m = x_m;
  o.orientation_availability = static_cast<std::uint8_t>(OrientationAvailability::kAvailable);
  o.shape = {ObjectShape::kPolygon, {{-1.0, -1.0}, {3.0, -1.0}, {3.0, 1.0}}, 0.0, 0.0, 3.25};
  return o;
}

TEST(TrackerIdentities, AMessageAndItsFrameMeetInEitherOrderBoundedByCountAndByTheReceiversClock) {
  std::int64_t now = 0;
  TrackerIdentities meeting(2, 500 * kMs, [&] { return now; });
  auto message_of = [](std::int64_t stamp_ns) {
    TrackedObjects m;
    m.stamp_ns = stamp_ns;
    m.frame_id = "map";
    m.objects = {tracked_object(7, 1.0)};
    return to_tracked_frame(m, "map", 0).value();
  };
  auto joined_of = [](const std::string& source, std::int64_t stamp_ns) {
    return JoinedFrame{source, frame(stamp_ns, 0, {agent(1, 0, 0)}), 100 * kMs, {}};
  };
  const core::AgentId tracked_id = agent_id_of(tracked_object(7, 0).uuid);
  EXPECT_FALSE(meeting.add("tracker", message_of(100)));
  auto met = meeting.meet(joined_of("tracker", 100));
  ASSERT_TRUE(met) << "the message came first";
  ASSERT_EQ(met->identities.size(), 1u);
  EXPECT_EQ(met->identities.begin()->first, tracked_id);
  EXPECT_EQ(met->joined.frame.stamp_ns, 100);
  EXPECT_EQ(meeting.waiting(), 0u) << "met once, then gone";
  EXPECT_FALSE(meeting.meet(joined_of("tracker", 200))) << "the frame waits for its message";
  EXPECT_FALSE(meeting.add("other", message_of(200))) << "another source's message of that stamp";
  met = meeting.add("tracker", message_of(200));
  ASSERT_TRUE(met) << "the frame came first";
  EXPECT_EQ(met->joined.source_id, "tracker");
  EXPECT_EQ(met->identities.count(tracked_id), 1u);
  EXPECT_EQ(meeting.frames_given_up(), 0u);
  // Bounded by count: a third wait lets go of the oldest, a frame given up, a message not counted.
  EXPECT_FALSE(meeting.meet(joined_of("tracker", 300)));
  EXPECT_FALSE(meeting.meet(joined_of("tracker", 400)));  // with other's message of 200: the oldest goes
  EXPECT_EQ(meeting.frames_given_up(), 0u);
  EXPECT_FALSE(meeting.add("tracker", message_of(500)));  // frame 300 goes
  EXPECT_EQ(meeting.frames_given_up(), 1u);
  EXPECT_FALSE(meeting.add("tracker", message_of(300))) << "its frame was given up: the message waits";
  EXPECT_EQ(meeting.frames_given_up(), 2u) << "and frame 400 goes";
  now = 500 * kMs;
  EXPECT_EQ(meeting.expire(), 2u) << "waited for max_wait on the receiver's clock";
  EXPECT_EQ(meeting.frames_given_up(), 2u) << "messages let go are no frames given up";
  EXPECT_EQ(meeting.waiting(), 0u);
}

// Planning follows an object by the tracker's UUID: what the tracker said of an object goes out
// with the frame made of the same message; an agent the message does not hold keeps RoadCast's.
TEST(AdapterStage, ObjectsCarryTheTrackersIdentityOfTheirFrame) {
  config::AutowareAdapterConfig config;
  config.mutable_tracker()->set_source_id("tracker");
  AdapterStage stage(config, [](core::ServiceEvent, const std::string&, std::uint64_t) {});
  TrackedObjects m;
  m.stamp_ns = 5 * kMs;
  m.frame_id = "map";
  m.objects = {tracked_object(7, 1.0)};
  EXPECT_TRUE(stage.add_tracked("tracker", m).validation.rejections.empty());
  const core::AgentId tracked_id = agent_id_of(tracked_object(7, 0).uuid);
  stage.add_agents("tracker", frame(5 * kMs, 3, {agent(tracked_id, 1, 0), agent(99, 5, 0)}));
  const auto r = stage.add_forecast(part("tracker", 5 * kMs, 3, 0, 1, {}));
  ASSERT_TRUE(r.output);
  ASSERT_EQ(r.output->objects.size(), 2u);
  const PredictedObject& o = r.output->objects[0];
  EXPECT_EQ(o.uuid, tracked_object(7, 0).uuid);
  ASSERT_EQ(o.classification.size(), 2u) << "every classification, as the tracker gave them";
  EXPECT_EQ(o.classification[0].label, 3);
  EXPECT_FLOAT_EQ(o.classification[1].probability, 0.25F);
  EXPECT_EQ(o.shape.type, ObjectShape::kPolygon);
  EXPECT_EQ(o.shape.footprint_m.size(), 3u);
  EXPECT_FLOAT_EQ(o.existence_probability, 0.625F);
  EXPECT_EQ(r.output->objects[1].uuid, object_uuid("tracker", 99)) << "not in the tracker's message: RoadCast's own";
  m.frame_id = "base_link";
  const auto refused = stage.add_tracked("tracker", m);
  EXPECT_EQ(refused.refused(), core::RejectReason::kMalformedSample) << "RoadCast runs no TF";
}

// Planning follows an object by the tracker's UUID, so a frame of the tracker's source never goes
// out under RoadCast's ids: it waits for its message (which may come after the forecasts), and is
// given up and counted when the message never comes. Other sources do not wait.
TEST(AdapterStage, AFrameOfTheTrackersSourceGoesOutOnlyWithItsMessage) {
  std::int64_t now = 0;
  config::AutowareAdapterConfig config;
  config.mutable_tracker()->set_source_id("tracker");
  std::uint64_t given_up = 0;
  AdapterStage stage(
      config,
      [&](core::ServiceEvent e, const std::string&, std::uint64_t n) { given_up += e == core::ServiceEvent::kFrameGivenUp ? n : 0; },
      [&] { return now; });
  TrackedObjects m;
  m.stamp_ns = 5 * kMs;
  m.frame_id = "map";
  m.objects = {tracked_object(7, 1.0)};
  const core::AgentId tracked_id = agent_id_of(tracked_object(7, 0).uuid);
  stage.add_agents("tracker", frame(5 * kMs, 3, {agent(tracked_id, 1, 0)}));
  EXPECT_FALSE(stage.add_forecast(part("tracker", 5 * kMs, 3, 0, 1, {})).output) << "complete, but its message is not in";
  const auto r = stage.add_tracked("tracker", m);
  ASSERT_TRUE(r.output) << "the message completes the frame that waited";
  ASSERT_EQ(r.output->objects.size(), 1u);
  EXPECT_EQ(r.output->objects[0].uuid, tracked_object(7, 0).uuid);
  // A frame whose message was lost: given up on the adapter's clock, never out under RoadCast's ids.
  stage.add_agents("tracker", frame(6 * kMs, 4, {agent(tracked_id, 1, 0)}));
  EXPECT_FALSE(stage.add_forecast(part("tracker", 6 * kMs, 4, 0, 1, {})).output);
  now = 2'000 * kMs;
  stage.expire();
  EXPECT_EQ(given_up, 1u);
  m.stamp_ns = 6 * kMs;
  EXPECT_FALSE(stage.add_tracked("tracker", m).output) << "given up: nothing waits for the message";
  // Another source's frame goes out at once.
  stage.add_agents("lidar", frame(7 * kMs, 0, {agent(1, 1, 0)}));
  const auto other = stage.add_forecast(part("lidar", 7 * kMs, 0, 0, 1, {}));
  ASSERT_TRUE(other.output);
  EXPECT_EQ(other.output->objects[0].uuid, object_uuid("lidar", 1));
}

// Planning keeps the last objects it heard of: a clear road (a frame sent without agents) goes out
// at once as PredictedObjects without objects; a frame whose agents were all refused does not.
TEST(AdapterStage, AClearRoadGoesOutAtOnceAsNoObjects) {
  const config::AutowareAdapterConfig config;
  ASSERT_TRUE(config.validation().reject_empty_frames());
  AdapterStage stage(config, [](core::ServiceEvent, const std::string&, std::uint64_t) {});
  const auto clear = stage.add_agents("tracker", frame(7 * kMs, 4, {}));
  ASSERT_TRUE(clear.output);
  EXPECT_EQ(clear.output->stamp_ns, 7 * kMs);
  EXPECT_TRUE(clear.output->objects.empty());
  EXPECT_EQ(stage.pending_frames(), 0u) << "nothing waits for a forecast";
  core::Agent bad = agent(3, 1, 0);
  bad.x_m = std::nan("");
  const auto refused = stage.add_agents("tracker", frame(8 * kMs, 5, {bad}));
  EXPECT_FALSE(refused.output) << "not claimed clear";
}

TEST(AutowareAdapterConfig, TheDefaultOutputIsAutowaresObjectsTopic) {
  EXPECT_EQ(config::AutowareAdapterConfig().output_topic(), core::kAutowareObjectsTopic);
}

}  // namespace
}  // namespace roadcast::autoware

// The conversions as the first line of defence: a sample from a foreign writer whose arrays
// disagree with its own sizes is refused with a reason (malformed_sample) instead of being read
// out of bounds, and a class code outside the enum reaches the validator to be refused there.
#include <cmath>
#include <limits>
#include <numbers>
#include <tuple>

#include <gtest/gtest.h>

#include "steps/agent_frame_conversion.h"
#include "steps/autoware_step.h"
#include "steps/predicted_objects_message.h"
#include "steps/spectrum_conversion.h"
#include "steps/tracked_objects_message.h"
#include "steps/tracker_input_step.h"
#include "steps/trajectory_conversion.h"
#include "tracked_objects_sample.h"

namespace roadcast::steps {
namespace {

// Why the conversion refused, or "" when it converted.
template <typename T>
std::string refusal(const core::Expected<T>& converted) {
  return converted ? std::string() : converted.error();
}

::roadcast_msgs::msg::TrafficGraph graph(std::size_t agents, std::uint32_t k) {
  ::roadcast_msgs::msg::TrafficGraph g;
  g.source_id("s");
  g.k(k);
  for (std::size_t i = 0; i < agents; ++i) g.agent_ids().push_back(i + 1);
  g.embedding().assign(agents * k, 0.5);
  g.theta_rate_distinct().assign(agents, 0.1);
  g.theta_rate_weighted().assign(agents, 0.2);
  return g;
}

TEST(DdsConversion, AGraphWhoseArraysDisagreeIsRefusedWithAReason) {
  EXPECT_TRUE(to_spectrum_observation(graph(3, 4), config::BehaviorConfig::DISTINCT_NEIGHBOURS));
  auto short_embedding = graph(3, 4);
  short_embedding.embedding().pop_back();
  EXPECT_NE(refusal(to_spectrum_observation(short_embedding, config::BehaviorConfig::DISTINCT_NEIGHBOURS)).find("embedding of 11"),
            std::string::npos);
  auto no_k = graph(3, 0);
  EXPECT_FALSE(to_spectrum_observation(no_k, config::BehaviorConfig::DISTINCT_NEIGHBOURS));
  auto few_rates = graph(3, 4);
  few_rates.theta_rate_weighted().resize(1);
  EXPECT_TRUE(to_spectrum_observation(few_rates, config::BehaviorConfig::DISTINCT_NEIGHBOURS)) << "the other reading";
  EXPECT_FALSE(to_spectrum_observation(few_rates, config::BehaviorConfig::WEIGHTED_DEGREE));
}

// Found by fuzz_traffic_graph: entries no unit eigenvector has reached stream 2.
TEST(DdsConversion, AGraphWhoseEmbeddingIsNoUnitEigenvectorIsRefused) {
  const auto variant = config::BehaviorConfig::DISTINCT_NEIGHBOURS;
  for (double bad : {std::nan(""), std::numeric_limits<double>::infinity(), 1e300, -1.5}) {
    auto g = graph(3, 4);
    g.embedding()[5] = bad;
    EXPECT_NE(refusal(to_spectrum_observation(g, variant)).find("agent row 1"), std::string::npos) << bad;
  }
  auto edge = graph(3, 4);
  edge.embedding()[0] = -1.0;
  EXPECT_TRUE(to_spectrum_observation(edge, variant)) << "an eigenvector of one agent is all +-1";
  auto infinite_rate = graph(3, 4);
  infinite_rate.theta_rate_distinct()[2] = -std::numeric_limits<double>::infinity();
  EXPECT_FALSE(to_spectrum_observation(infinite_rate, variant));
  auto undefined_rate = graph(3, 4);
  undefined_rate.theta_rate_distinct()[2] = std::nan("");
  EXPECT_TRUE(to_spectrum_observation(undefined_rate, variant)) << "NaN: theta' not yet defined";
  EXPECT_FALSE(to_spectrum_observation(graph(0, 100000), variant)) << "k beyond 64, even with no agents";
}

TEST(DdsConversion, ASpectrumForecastWhoseRatesDisagreeIsRefused) {
  ::roadcast_msgs::msg::SpectrumForecast f;
  f.agent_ids({1, 2});
  f.steps(3);
  f.theta_rate().assign(6, 0.1);
  const auto ok = forecast_theta_rates(f);
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->size(), 3u);
  f.theta_rate().resize(5);
  EXPECT_NE(refusal(forecast_theta_rates(f)).find("5 theta' values for 3 steps of 2 agents"), std::string::npos);
  f.agent_ids().clear();
  f.theta_rate().clear();
  f.steps(4'000'000'000u);  // no agents, so no rates are missing: refused for the step count alone
  EXPECT_NE(refusal(forecast_theta_rates(f)).find("limit"), std::string::npos) << "nothing is sized by a foreign writer's step count";
}

TEST(DdsConversion, AnUnknownClassCodeReachesTheValidator) {
  ::roadcast_msgs::msg::AgentFrame s;
  ::roadcast_msgs::msg::Agent a;
  for (const std::uint8_t code : {std::uint8_t{77}, std::uint8_t{255}}) {
    a.agent_class(code);
    s.agents().push_back(a);
  }
  const core::Frame f = to_core_frame(s);
  EXPECT_EQ(static_cast<int>(f.agents[0].cls), 77);
  EXPECT_EQ(static_cast<int>(f.agents[1].cls), 255);
  EXPECT_EQ(core::agent_class_name(f.agents[1].cls), "invalid") << "an unknown code is not made a known class";
}

TEST(DdsConversion, PredictedObjectsCarryEachHeadingAsItsQuaternionAndStampsAsRos2Times) {
  autoware::PredictedObjects objects;
  objects.stamp_ns = -1'500'000'000;  // before the epoch: seconds floored, nanoseconds positive
  const std::vector<double> yaws = {
      0.0, 1e-9, 0.5, std::numbers::pi / 2, 3.0, std::numbers::pi - 1e-12, std::numbers::pi, -std::numbers::pi, -3.0, -std::numbers::pi / 2,
      -0.5};
  autoware::PredictedObject& o = objects.objects.emplace_back();
  o.pose = autoware::planar_pose(1.0, 2.0, 0.0);
  autoware::PredictedPath& path = o.paths.emplace_back();
  path.time_step_ns = 2'250'000'000;
  for (double yaw : yaws) path.poses.push_back(autoware::planar_pose(0, 0, yaw));
  ::autoware_perception_msgs::msg::PredictedObjects m;
  to_predicted_objects_message(objects, "odom", m);
  EXPECT_EQ(m.header().stamp().sec(), -2);
  EXPECT_EQ(m.header().stamp().nanosec(), 500'000'000u);
  EXPECT_EQ(m.header().frame_id(), "odom");
  const auto& p = m.objects().at(0).kinematics().predicted_paths().at(0);
  EXPECT_EQ(p.time_step().sec(), 2);
  EXPECT_EQ(p.time_step().nanosec(), 250'000'000u);
  for (std::size_t i = 0; i < yaws.size(); ++i) {
    const auto& q = p.path().at(i).orientation();
    // The same rotation as (0, 0, sin(yaw/2), cos(yaw/2)), up to the sign every quaternion has twice.
    const double sign = q.w() * std::cos(yaws[i] / 2) + q.z() * std::sin(yaws[i] / 2) >= 0 ? 1.0 : -1.0;
    EXPECT_NEAR(sign * q.z(), std::sin(yaws[i] / 2), 1e-12) << yaws[i];
    EXPECT_NEAR(sign * q.w(), std::cos(yaws[i] / 2), 1e-12) << yaws[i];
    EXPECT_EQ(q.x(), 0.0);
    EXPECT_EQ(q.y(), 0.0);
    EXPECT_NEAR(q.z() * q.z() + q.w() * q.w(), 1.0, 1e-15) << yaws[i];
  }
}

TEST(DdsConversion, AForecastPartThatDoesNotConvertIsRefusedWithAReason) {
  ::roadcast_msgs::msg::TrajectoryForecast t;
  t.shard_index(2);
  t.shard_count(2);
  EXPECT_NE(refusal(to_forecast_part(t)).find("shard_index 2 of shard_count 2"), std::string::npos);
  t.shard_index(0);
  ::roadcast_msgs::msg::AgentTrajectory a;
  a.agent_id(5);
  ::roadcast_msgs::msg::TrajectoryMode mode;
  mode.mean_x_m({1, 2});
  mode.mean_y_m({1, 2});
  mode.sigma_x_m({1, 2});
  mode.sigma_y_m({1});
  mode.rho({0, 0});
  a.modes().push_back(mode);
  t.agents().push_back(a);
  EXPECT_NE(refusal(to_forecast_part(t)).find("agent 5, mode 0"), std::string::npos);
  t.agents()[0].modes()[0].sigma_y_m({1, 2});
  t.agents()[0].modes()[0].steps_past_lanes(3);
  EXPECT_NE(refusal(to_forecast_part(t)).find("agent 5, mode 0: steps_past_lanes 3 of 2 steps"), std::string::npos);
  t.agents()[0].modes()[0].steps_past_lanes(1);
  const auto part = to_forecast_part(t);
  ASSERT_TRUE(part);
  EXPECT_EQ(part->agents.at(0).modes.at(0).steps[1].mean_x_m, 2.0);
  EXPECT_EQ(part->agents.at(0).modes.at(0).steps_past_lanes, 1u);
}
TEST(DdsConversion, TrackedObjectsArriveFieldForField) {
  namespace ap = ::autoware_perception_msgs::msg;
  const autoware::TrackedObjects t = to_tracked_objects(testing::tracked_objects_sample());
  EXPECT_EQ(t.stamp_ns, 1'700'000'001'250'000'000);
  EXPECT_EQ(t.frame_id, "map");
  ASSERT_EQ(t.objects.size(), 2u);
  const autoware::TrackedObject& got = t.objects[1];
  EXPECT_EQ(got.uuid[0], 116);
  EXPECT_EQ(got.uuid[15], 131);
  EXPECT_FLOAT_EQ(got.existence_probability, 0.625F);
  ASSERT_EQ(got.classification.size(), 1u);
  EXPECT_EQ(got.classification[0].label, ap::ObjectClassification_Constants::BUS);
  EXPECT_FLOAT_EQ(got.classification[0].probability, 0.75F);
  EXPECT_DOUBLE_EQ(got.x_m, 31.5);
  EXPECT_DOUBLE_EQ(got.y_m, -8.25);
  EXPECT_DOUBLE_EQ(got.orientation_xyzw[2], 0.5);
  EXPECT_DOUBLE_EQ(got.orientation_xyzw[3], 0.8660254037844386);
  EXPECT_DOUBLE_EQ(got.pose_covariance[0], 0.04);
  EXPECT_DOUBLE_EQ(got.longitudinal_mps, 6.5);
  EXPECT_DOUBLE_EQ(got.lateral_mps, 0.25);
  EXPECT_DOUBLE_EQ(got.twist_covariance[7], 0.09);
  EXPECT_EQ(got.orientation_availability, ap::TrackedObjectKinematics_Constants::SIGN_UNKNOWN);
  EXPECT_TRUE(got.is_stationary);
  EXPECT_FALSE(t.objects[0].is_stationary);
  EXPECT_EQ(got.shape.type, autoware::ObjectShape::kPolygon);
  ASSERT_EQ(got.shape.footprint_m.size(), 1u);
  EXPECT_DOUBLE_EQ(got.shape.footprint_m[0][0], 2.25);
  EXPECT_DOUBLE_EQ(got.shape.footprint_m[0][1], -1.0);
  EXPECT_DOUBLE_EQ(got.shape.z_m, 3.25);
}

// What roadcast-replay --as tracked-objects writes is what the input side reads, field for field.
TEST(DdsConversion, TrackedObjectsWrittenReadBackFieldForField) {
  const autoware::TrackedObjects t = to_tracked_objects(testing::tracked_objects_sample());
  ::autoware_perception_msgs::msg::TrackedObjects m;
  to_tracked_objects_message(t, m);
  const autoware::TrackedObjects back = to_tracked_objects(m);
  EXPECT_EQ(back.stamp_ns, t.stamp_ns);
  EXPECT_EQ(back.frame_id, t.frame_id);
  ASSERT_EQ(back.objects.size(), t.objects.size());
  for (std::size_t i = 0; i < t.objects.size(); ++i) {
    const autoware::TrackedObject &a = t.objects[i], &b = back.objects[i];
    EXPECT_EQ(b.uuid, a.uuid);
    EXPECT_EQ(b.existence_probability, a.existence_probability);
    ASSERT_EQ(b.classification.size(), a.classification.size());
    EXPECT_EQ(b.classification[0].label, a.classification[0].label);
    EXPECT_EQ(b.classification[0].probability, a.classification[0].probability);
    EXPECT_EQ(std::tie(b.x_m, b.y_m, b.orientation_xyzw, b.pose_covariance), std::tie(a.x_m, a.y_m, a.orientation_xyzw, a.pose_covariance));
    EXPECT_EQ(std::tie(b.longitudinal_mps, b.lateral_mps, b.twist_covariance),
              std::tie(a.longitudinal_mps, a.lateral_mps, a.twist_covariance));
    EXPECT_EQ(std::tie(b.orientation_availability, b.is_stationary), std::tie(a.orientation_availability, a.is_stationary));
    EXPECT_EQ(std::tie(b.shape.type, b.shape.footprint_m, b.shape.x_m, b.shape.y_m, b.shape.z_m),
              std::tie(a.shape.type, a.shape.footprint_m, a.shape.x_m, a.shape.y_m, a.shape.z_m));
  }
  EXPECT_EQ(m.objects()[0].kinematics().acceleration_with_covariance().accel().linear().x(), 0.0) << "lib/ keeps no acceleration";
}

// roadcast-autoware with a tracker: the tracker's message is kept, makes no output, and a refused
// one is counted.
TEST(AutowareStep, KeepsTheTrackersMessagesAndCountsARefusedOne) {
  runtime::ServiceCounters counters;
  config::AutowareAdapterConfig config;
  config.mutable_tracker();
  AutowareStep step(config, counters);
  ::autoware_perception_msgs::msg::PredictedObjects out;
  EXPECT_FALSE(step.process(testing::tracked_objects_sample(), out));
  EXPECT_EQ(counters.snapshot().rejected.count(core::RejectReason::kMalformedSample), 0);
  auto elsewhere = testing::tracked_objects_sample();
  elsewhere.header().frame_id("base_link");
  EXPECT_FALSE(step.process(elsewhere, out));
  EXPECT_EQ(counters.snapshot().rejected.count(core::RejectReason::kMalformedSample), 1) << "RoadCast runs no TF";
}

TEST(TrackerInputStep, ATrackersMessageGoesOutAsTheSourcesNextAgentFrame) {
  runtime::ServiceCounters counters;
  config::AutowareInputConfig config;
  config.mutable_tracker()->set_source_id("tracker-front");
  TrackerInputStep step(config, counters);
  ::roadcast_msgs::msg::AgentFrame out;
  ASSERT_TRUE(step.process(testing::tracked_objects_sample(), out));
  EXPECT_EQ(out.source_id(), "tracker-front");
  EXPECT_EQ(out.stamp_ns(), 1'700'000'001'250'000'000);
  EXPECT_EQ(out.sequence_number(), 0u);
  ASSERT_EQ(out.agents().size(), 2u);
  EXPECT_EQ(out.agents()[1].agent_class(), ::roadcast_msgs::msg::Agent_Constants::TRUCK) << "a bus";
  EXPECT_DOUBLE_EQ(out.agents()[1].x_m(), 31.5);
  auto elsewhere = testing::tracked_objects_sample();
  elsewhere.header().frame_id("base_link");
  EXPECT_FALSE(step.process(elsewhere, out));
  EXPECT_EQ(counters.snapshot().rejected.count(core::RejectReason::kMalformedSample), 1);
  ASSERT_TRUE(step.process(testing::tracked_objects_sample(), out));
  EXPECT_EQ(out.sequence_number(), 1u);
}

}  // namespace
}  // namespace roadcast::steps

// Autoware's tracked objects as RoadCast frames (autoware::to_tracked_frame): ids from the UUIDs,
// the class of the most probable label, the twist turned into the map's frame, sizes from each
// kind of shape, the heading by what the tracker knows of the orientation, and a message in
// another frame refused. And a frame as the tracker's message (autoware::tracked_objects_of),
// which reads back as the same agents.
#include <cmath>
#include <set>

#include <gtest/gtest.h>

#include "autoware/object_uuid.h"
#include "autoware/tracked_frame.h"
#include "autoware/tracked_objects_of_frame.h"
#include "autoware/tracker_input.h"
#include "core/frame_validator.h"

namespace roadcast::autoware {
namespace {

std::array<double, 4> yaw_quaternion(double yaw) { return {0.0, 0.0, std::sin(yaw / 2), std::cos(yaw / 2)}; }

TrackedObject object(std::uint8_t first_byte, double yaw, double longitudinal_mps, double lateral_mps) {
  TrackedObject o;
  for (std::size_t i = 0; i < 16; ++i) o.uuid[i] = static_cast<std::uint8_t>(first_byte + i);
  o.existence_probability = 0.75F;
  o.classification = {{1, 0.9F}};  // CAR
  o.x_m = 100.0;
  o.y_m = -20.0;
  o.orientation_xyzw = yaw_quaternion(yaw);
  o.longitudinal_mps = longitudinal_mps;
  o.lateral_mps = lateral_mps;
  o.orientation_availability = static_cast<std::uint8_t>(OrientationAvailability::kAvailable);
  o.shape.x_m = 4.5;
  o.shape.y_m = 1.8;
  o.shape.z_m = 1.5;
  return o;
}

TrackedObjects message(std::vector<TrackedObject> objects) {
  TrackedObjects m;
  m.stamp_ns = 1'700'000'000'250'000'000;
  m.frame_id = "map";
  m.objects = std::move(objects);
  return m;
}

TEST(AgentIdOfUuid, IsAHashSoEveryProcessGivesTheSameIdAndPatternsDoNotCollide) {
  std::array<std::uint8_t, 16> zero{};
  EXPECT_EQ(agent_id_of(zero), 0x88201fb960ff6465ULL) << "FNV-1a of 16 zero bytes: the same in every process";
  std::set<core::AgentId> ids;
  for (int first = 0; first < 256; ++first) {
    std::array<std::uint8_t, 16> counting{};
    for (std::size_t i = 0; i < 16; ++i) counting[i] = static_cast<std::uint8_t>(first + i);
    ids.insert(agent_id_of(counting));
    std::array<std::uint8_t, 16> numbered{};
    numbered[15] = static_cast<std::uint8_t>(first);  // a UUID made from a track number
    ids.insert(agent_id_of(numbered));
  }
  EXPECT_EQ(ids.size(), 512u) << "no two of 512 patterned UUIDs share an id";
}

TEST(TrackedFrame, EachObjectIsAnAgentWithItsMotionInTheMapsFrame) {
  const double yaw = M_PI / 6;
  const auto tracked = to_tracked_frame(message({object(0, yaw, 10.0, 1.0), object(16, 0.0, 0.0, 0.0)}), "map", 7);
  ASSERT_TRUE(tracked) << tracked.error();
  EXPECT_EQ(tracked->frame.stamp_ns, 1'700'000'000'250'000'000) << "the header's stamp";
  EXPECT_EQ(tracked->frame.sequence, 7u);
  ASSERT_EQ(tracked->frame.agents.size(), 2u);
  const core::Agent& car = tracked->frame.agents[0];
  EXPECT_EQ(car.id, agent_id_of(object(0, 0, 0, 0).uuid));
  EXPECT_EQ(car.cls, core::AgentClass::kCar);
  EXPECT_DOUBLE_EQ(car.x_m, 100.0);
  EXPECT_DOUBLE_EQ(car.y_m, -20.0);
  EXPECT_NEAR(car.heading_rad, yaw, 1e-12);
  ASSERT_TRUE(car.has_velocity);
  EXPECT_NEAR(car.vx_mps, 10.0 * std::cos(yaw) - 1.0 * std::sin(yaw), 1e-12) << "the twist is in the object's frame";
  EXPECT_NEAR(car.vy_mps, 10.0 * std::sin(yaw) + 1.0 * std::cos(yaw), 1e-12);
  EXPECT_DOUBLE_EQ(car.length_m, 4.5);
  EXPECT_DOUBLE_EQ(car.width_m, 1.8);
  ASSERT_EQ(tracked->identity.size(), 2u);
  EXPECT_EQ(tracked->identity[0].uuid, object(0, 0, 0, 0).uuid) << "what Autoware follows the object by, as it came";
  EXPECT_FLOAT_EQ(tracked->identity[0].existence_probability, 0.75F);
  EXPECT_DOUBLE_EQ(tracked->identity[0].shape.z_m, 1.5);
  EXPECT_NE(tracked->frame.agents[1].id, car.id);
}

TEST(TrackedFrame, AMessageInAnotherFrameIsRefusedWhole) {
  auto m = message({object(0, 0.0, 1.0, 0.0)});
  m.frame_id = "base_link";
  const auto tracked = to_tracked_frame(m, "map", 1);
  ASSERT_FALSE(tracked);
  EXPECT_NE(tracked.error().find("'base_link', not the map frame 'map'"), std::string::npos) << tracked.error();
}

TEST(TrackedFrame, TheClassIsTheMostProbableLabelsAndAnUnknownCodeIsTheValidatorsToRefuse) {
  EXPECT_EQ(agent_class_of({{1, 0.3F}, {3, 0.6F}, {7, 0.1F}}), core::AgentClass::kTruck) << "a bus is a big vehicle";
  EXPECT_EQ(agent_class_of({{5, 0.5F}, {7, 0.5F}}), core::AgentClass::kCyclist) << "the first of equals";
  EXPECT_EQ(agent_class_of({}), core::AgentClass::kOther) << "no classification: unknown";
  EXPECT_EQ(agent_class_of({{8, 1.0F}}), core::AgentClass::kOther) << "an animal";
  EXPECT_EQ(agent_class_of({{7, 1.0F}}), core::AgentClass::kPedestrian);
  auto unknown_code = object(0, 0.0, 1.0, 0.0);
  unknown_code.classification = {{42, 1.0F}};
  auto tracked = to_tracked_frame(message({unknown_code, object(16, 0.0, 1.0, 0.0)}), "map", 1);
  ASSERT_TRUE(tracked);
  const core::ValidationResult v = core::FrameValidator().validate(tracked->frame);
  ASSERT_EQ(v.rejections.size(), 1u);
  EXPECT_EQ(v.rejections[0].reason, core::RejectReason::kUnknownClass);
  EXPECT_EQ(tracked->frame.agents.size(), 1u) << "the other object kept";
}

TEST(TrackedFrame, TheHeadingFollowsWhatTheTrackerKnowsOfTheOrientation) {
  auto backwards = object(0, 0.0, -5.0, 0.0);  // along x, moving towards -x
  backwards.orientation_availability = static_cast<std::uint8_t>(OrientationAvailability::kSignUnknown);
  auto no_orientation = object(16, 0.0, 0.0, 3.0);  // moving along +y
  no_orientation.orientation_availability = static_cast<std::uint8_t>(OrientationAvailability::kUnavailable);
  auto standing = object(32, 0.4, 0.1, 0.0);
  standing.orientation_availability = static_cast<std::uint8_t>(OrientationAvailability::kUnavailable);
  auto trusted = object(48, 0.0, -5.0, 0.0);  // reversing, and the tracker knows its front
  const auto tracked = to_tracked_frame(message({backwards, no_orientation, standing, trusted}), "map", 1);
  ASSERT_TRUE(tracked);
  const auto& a = tracked->frame.agents;
  EXPECT_NEAR(std::abs(a[0].heading_rad), M_PI, 1e-12) << "the end of the axis it moves towards";
  EXPECT_NEAR(a[0].vx_mps, -5.0, 1e-12) << "the velocity is the same either way";
  EXPECT_NEAR(a[1].heading_rad, M_PI / 2, 1e-12) << "no orientation: the direction of motion";
  EXPECT_NEAR(a[2].heading_rad, 0.4, 1e-12) << "too slow to tell: the orientation as given";
  EXPECT_NEAR(a[3].heading_rad, 0.0, 1e-12) << "a full orientation is kept though it reverses";
}

TEST(TrackedFrame, SizesComeFromEveryKindOfShape) {
  auto cylinder = object(0, 0.0, 0.0, 0.0);
  cylinder.shape.type = ObjectShape::kCylinder;
  cylinder.shape.x_m = 0.6;
  auto polygon = object(16, 0.0, 0.0, 0.0);
  polygon.shape.type = ObjectShape::kPolygon;
  polygon.shape.footprint_m = {{-2.0, -0.9}, {2.5, -0.9}, {2.5, 1.0}, {-2.0, 1.0}};
  const auto tracked = to_tracked_frame(message({cylinder, polygon}), "map", 1);
  ASSERT_TRUE(tracked);
  EXPECT_DOUBLE_EQ(tracked->frame.agents[0].length_m, 0.6);
  EXPECT_DOUBLE_EQ(tracked->frame.agents[0].width_m, 0.6) << "a cylinder's diameter both ways";
  EXPECT_DOUBLE_EQ(tracked->frame.agents[1].length_m, 4.5);
  EXPECT_DOUBLE_EQ(tracked->frame.agents[1].width_m, 1.9) << "the footprint's extent";
}

// Each message the next frame of one source: a refused message takes no number (the stages count
// no gap for it), a bad object is dropped with its identity, the rest kept in step.
// What roadcast-replay --as tracked-objects sends reads back, through the input side's conversion,
// as the frame it was made of: motion, heading, class and size; only the ids are the UUIDs' hashes.
TEST(TrackedObjectsOfFrame, ReadsBackAsTheFrameItWasMadeOf) {
  core::Frame frame;
  frame.stamp_ns = 1'700'000'000'500'000'000;
  const auto agent = [](core::AgentId id, core::AgentClass cls, double heading_rad, bool has_velocity) {
    core::Agent a;
    a.id = id;
    a.cls = cls;
    a.x_m = 10.0 * static_cast<double>(id);
    a.y_m = -3.5;
    a.heading_rad = heading_rad;
    a.has_velocity = has_velocity;
    a.vx_mps = has_velocity ? 4.0 : 0.0;
    a.vy_mps = has_velocity ? -1.5 : 0.0;
    a.length_m = 4.25;
    a.width_m = 1.75;
    return a;
  };
  frame.agents = {agent(1, core::AgentClass::kCar, 2.5, true), agent(2, core::AgentClass::kPedestrian, -0.75, true),
                  agent(3, core::AgentClass::kTruck, 0.25, false)};
  const TrackedObjects sent = tracked_objects_of(frame, "scene-7", "map");
  EXPECT_EQ(sent.stamp_ns, frame.stamp_ns);
  EXPECT_EQ(sent.frame_id, "map");
  ASSERT_EQ(sent.objects.size(), 3u);
  EXPECT_EQ(sent.objects[0].uuid, object_uuid("scene-7", 1)) << "a track keeps its UUID";
  EXPECT_EQ(sent.objects[1].classification[0].label, static_cast<std::uint8_t>(ObjectLabel::kPedestrian));
  EXPECT_DOUBLE_EQ(sent.objects[1].shape.z_m, 1.7) << "the class's default height";
  EXPECT_EQ(sent.objects[2].twist_covariance[0], 900.0) << "an unmeasured velocity is unknown, not zero";
  const TrackedFrame back = to_tracked_frame(sent, "map", 4).value();
  ASSERT_EQ(back.frame.agents.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    const core::Agent& a = frame.agents[i];
    const core::Agent& b = back.frame.agents[i];
    EXPECT_EQ(b.id, agent_id_of(object_uuid("scene-7", a.id)));
    EXPECT_EQ(b.cls, a.cls);
    EXPECT_DOUBLE_EQ(b.x_m, a.x_m);
    EXPECT_DOUBLE_EQ(b.y_m, a.y_m);
    EXPECT_NEAR(b.heading_rad, a.heading_rad, 1e-12);
    EXPECT_NEAR(b.vx_mps, a.vx_mps, 1e-12) << i;
    EXPECT_NEAR(b.vy_mps, a.vy_mps, 1e-12) << i;
    EXPECT_DOUBLE_EQ(b.length_m, a.length_m);
    EXPECT_DOUBLE_EQ(b.width_m, a.width_m);
  }
}

TEST(TrackerInput, NumbersTheFramesItPublishesAndChecksTheirAgents) {
  TrackerInput input{config::AutowareInputConfig()};
  EXPECT_EQ(input.source_id(), "autoware");
  const auto first = input.process(message({object(0, 0.0, 1.0, 0.0)}));
  ASSERT_TRUE(first.output);
  EXPECT_EQ(first.output->frame.sequence, 0u);
  auto elsewhere = message({object(0, 0.0, 1.0, 0.0)});
  elsewhere.frame_id = "base_link";
  EXPECT_EQ(input.process(elsewhere).refused(), core::RejectReason::kMalformedSample);
  auto bad = object(16, 0.0, 1.0, 0.0);
  bad.x_m = std::nan("");
  const auto second = input.process(message({bad, object(32, 0.0, 1.0, 0.0)}));
  ASSERT_TRUE(second.output);
  EXPECT_EQ(second.output->frame.sequence, 1u) << "the refused message took no number";
  ASSERT_EQ(second.validation.rejections.size(), 1u);
  EXPECT_EQ(second.validation.rejections[0].reason, core::RejectReason::kNonFiniteValue);
  ASSERT_EQ(second.output->frame.agents.size(), 1u);
  ASSERT_EQ(second.output->identity.size(), 1u) << "the dropped object's identity went with it";
  EXPECT_EQ(second.output->identity[0].uuid, object(32, 0, 0, 0).uuid);
  EXPECT_EQ(second.output->frame.agents[0].id, agent_id_of(object(32, 0, 0, 0).uuid));
  EXPECT_EQ(input.next_sequence(), 2u);
  const auto clear = input.process(message({}));
  ASSERT_TRUE(clear.output) << "a clear road goes out, whatever validation.reject_empty_frames says";
  EXPECT_TRUE(clear.output->frame.agents.empty());
  EXPECT_EQ(clear.output->frame.sequence, 2u);
  const auto all_bad = input.process(message({bad}));
  EXPECT_FALSE(all_bad.output) << "a road whose only object was refused is not claimed clear";
  EXPECT_EQ(all_bad.validation.rejections.at(0).reason, core::RejectReason::kNonFiniteValue);
}

}  // namespace
}  // namespace roadcast::autoware

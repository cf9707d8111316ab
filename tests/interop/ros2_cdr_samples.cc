// Writes one sample of every RoadCast topic type, serialized exactly as its writer puts it on the
// wire (CDR with its encapsulation header), into DIR/<Type>.cdr, for ros2_decode.js to read with
// ROS 2's own decoders against ros2/roadcast_msgs; and roadcast-autoware's PredictedObjects, made
// by the adapter's own conversion, and a TrackedObjects as Autoware's tracker sends it (what
// RoadCast reads), against the Autoware and ROS 2 definitions of ros2/interfaces.
// Every field holds a value of its own, so a field read from the wrong place shows.
// Usage: ros2_cdr_samples DIR
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "../unit/tracked_objects_sample.h"
#include "dds/cdr_bytes.h"
#include "roadcast_dds/autoware_perceptionPubSubTypes.h"
#include "roadcast_dds/roadcastPubSubTypes.h"
#include "steps/predicted_objects_message.h"

namespace msg = ::roadcast_msgs::msg;

namespace {

template <typename PubSubType, typename T>
bool write(const std::string& dir, const std::string& type, const T& sample) {
  const std::string bytes = roadcast::dds::to_cdr<T, PubSubType>(sample);
  if (bytes.empty()) return false;
  std::ofstream out(dir + "/" + type + ".cdr", std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return static_cast<bool>(out);
}

msg::AgentFrame agent_frame() {
  msg::AgentFrame f;
  f.source_id("ros2-check");
  f.stamp_ns(1'700'000'000'123'456'789LL);
  f.sequence_number(42);
  for (int i = 0; i < 2; ++i) {
    msg::Agent a;
    a.id(1000 + i);
    a.agent_class(i == 0 ? msg::Agent_Constants::TRUCK : msg::Agent_Constants::PEDESTRIAN);
    a.x_m(12.5 + i);
    a.y_m(-3.25 - i);
    a.heading_rad(0.5);
    a.has_velocity(i == 0);
    a.vx_mps(7.0);
    a.vy_mps(-0.5);
    a.length_m(9.5);
    a.width_m(2.5);
    f.agents().push_back(a);
  }
  return f;
}

msg::TrafficGraph traffic_graph() {
  msg::TrafficGraph g;
  g.source_id("ros2-check");
  g.stamp_ns(5);
  g.sequence_number(6);
  g.mu_m(30.0);
  g.agent_ids({1000, 1001});
  msg::GraphEdge e;
  e.row_i(0);
  e.row_j(1);
  e.weight(0.25);
  g.edges().push_back(e);
  g.component_of_row({0, 0});
  g.component_count(1);
  g.k(2);
  g.embedding({0.1, 0.2, 0.3, 0.4});
  g.component_eigenvalues({0.0, 0.5});
  g.theta({1.5, 2.5});
  g.theta_rate_distinct({0.01, 0.02});
  g.theta_rate_weighted({0.03, 0.04});
  g.degree({0.25, 0.25});
  return g;
}

msg::SpectrumForecast spectrum_forecast() {
  msg::SpectrumForecast s;
  s.source_id("ros2-check");
  s.stamp_ns(7);
  s.sequence_number(8);
  s.method("stream2-synthetic");
  s.step_ns(100'000'000);
  s.steps(1);
  s.k(2);
  s.agent_ids({1000, 1001});
  s.agent_method({"stream2-synthetic", "persistence"});
  s.embedding({0.1, 0.2, 0.3, 0.4});
  s.theta_rate({0.05, 0.06});
  return s;
}

msg::TrajectoryForecast trajectory_forecast() {
  msg::TrajectoryForecast t;
  t.source_id("ros2-check");
  t.stamp_ns(9);
  t.sequence_number(10);
  t.method("stream1-synthetic-k6");
  t.step_ns(100'000'000);
  t.shard_index(1);
  t.shard_count(2);
  msg::AgentTrajectory a;
  a.agent_id(1000);
  a.method("stream1-synthetic-k6");
  for (int m = 0; m < 2; ++m) {
    msg::TrajectoryMode mode;
    mode.probability(m == 0 ? 0.75 : 0.25);
    mode.mean_x_m({13.0 + m, 14.0 + m, 15.0 + m});
    mode.mean_y_m({-3.0, -2.5, -2.0});
    mode.sigma_x_m({0.5F, 0.75F, 1.0F});
    mode.sigma_y_m({0.25F, 0.5F, 0.75F});
    mode.rho({0.125F, -0.125F, 0.0F});
    a.modes().push_back(mode);
  }
  t.agents().push_back(a);
  return t;
}

msg::BehaviorForecast behavior_forecast() {
  msg::BehaviorForecast b;
  b.source_id("ros2-check");
  b.stamp_ns(11);
  b.sequence_number(12);
  b.method("behavior-synthetic");
  b.horizon_s(0.0);
  msg::AgentBehavior a;
  a.agent_id(1001);
  a.label(msg::AgentBehavior_Constants::UNDERSPEEDING);
  a.theta_rate(0.125);
  b.agents().push_back(a);
  return b;
}

msg::ServiceStatus service_status() {
  msg::ServiceStatus s;
  s.service("roadcast-graph");
  s.instance("host:1234");
  s.stamp_ns(13);
  s.state(msg::ServiceStatus_Constants::RUNNING);
  s.method("graph");
  s.frames_in(100);
  s.frames_out(99);
  s.dropped(1);
  msg::RejectionCount r;
  r.reason("unknown_class");
  r.count(3);
  s.rejected().push_back(r);
  msg::EventCount e;
  e.event("source_evicted_idle");
  e.count(2);
  s.events().push_back(e);
  s.sources(4);
  s.tracked_agents(270);
  s.processing_p50_us(180.5);
  s.processing_p99_us(900.25);
  return s;
}

// Two objects, the first with two paths of three poses; covariances with a value per entry.
::autoware_perception_msgs::msg::PredictedObjects predicted_objects() {
  roadcast::autoware::PredictedObjects objects;
  objects.stamp_ns = 1'700'000'000'123'456'789LL;
  for (int i = 0; i < 2; ++i) {
    roadcast::autoware::PredictedObject& o = objects.objects.emplace_back();
    for (std::size_t b = 0; b < o.uuid.size(); ++b) o.uuid[b] = static_cast<std::uint8_t>(16 * i + b);
    o.classification = {
        {static_cast<std::uint8_t>(i == 0 ? roadcast::autoware::ObjectLabel::kTruck : roadcast::autoware::ObjectLabel::kPedestrian), 1.0F}};
    o.existence_probability = 0.875F;
    o.pose = roadcast::autoware::planar_pose(12.5 + i, -3.25, 0.5);
    for (std::size_t c = 0; c < o.pose_covariance.size(); ++c) o.pose_covariance[c] = 0.01 * static_cast<double>(c);
    o.longitudinal_mps = 7.0;
    o.lateral_mps = -0.5;
    o.twist_covariance[0] = 900.0;
    o.twist_covariance[7] = 400.0;
    o.shape = {roadcast::autoware::ObjectShape::kBoundingBox, {}, 9.5, 2.5, 3.5};
    for (int p = 0; i == 0 && p < 2; ++p) {
      roadcast::autoware::PredictedPath& path = o.paths.emplace_back();
      path.time_step_ns = 100'000'000;
      path.confidence = p == 0 ? 0.75F : 0.25F;
      for (int k = 0; k < 3; ++k) path.poses.push_back(roadcast::autoware::planar_pose(12.5 + k, -3.25 + p * k, 0.25 * k));
    }
  }
  ::autoware_perception_msgs::msg::PredictedObjects m;
  roadcast::steps::to_predicted_objects_message(objects, "map", m);
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s DIR\n", argv[0]);
    return 2;
  }
  const std::string dir = argv[1];
  msg::AgentFrame a = agent_frame();
  msg::TrafficGraph g = traffic_graph();
  msg::SpectrumForecast s = spectrum_forecast();
  msg::TrajectoryForecast t = trajectory_forecast();
  msg::BehaviorForecast b = behavior_forecast();
  msg::ServiceStatus st = service_status();
  msg::LoadProbe p;
  p.stamp_ns(15);
  p.sequence_number(16);
  p.payload({1, 2, 3, 250});
  const bool ok =
      write<msg::AgentFramePubSubType>(dir, "AgentFrame", a) && write<msg::TrafficGraphPubSubType>(dir, "TrafficGraph", g) &&
      write<msg::SpectrumForecastPubSubType>(dir, "SpectrumForecast", s) &&
      write<msg::TrajectoryForecastPubSubType>(dir, "TrajectoryForecast", t) &&
      write<msg::BehaviorForecastPubSubType>(dir, "BehaviorForecast", b) && write<msg::ServiceStatusPubSubType>(dir, "ServiceStatus", st) &&
      write<msg::LoadProbePubSubType>(dir, "LoadProbe", p) &&
      write<::autoware_perception_msgs::msg::PredictedObjectsPubSubType>(dir, "PredictedObjects", predicted_objects()) &&
      write<::autoware_perception_msgs::msg::TrackedObjectsPubSubType>(dir, "TrackedObjects", roadcast::testing::tracked_objects_sample());
  if (!ok) std::fprintf(stderr, "a sample could not be serialized or written into %s\n", dir.c_str());
  return ok ? 0 : 1;
}

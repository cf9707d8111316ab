#include "steps/sample_json.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

namespace roadcast::steps {
namespace {

using nlohmann::json;

// NaN (an undefined theta') has no JSON spelling: null.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// A float as its shortest decimal (0.3, not the double nearest it, 0.30000001192092896).
json number(float v) { return std::isfinite(v) ? json(std::strtod(fmt::format("{}", v).c_str(), nullptr)) : json(nullptr); }

template <typename T>
json numbers(const std::vector<T>& v) {
  json a = json::array();
  for (const T x : v) a.push_back(number(x));
  return a;
}

const char* label_name(std::uint8_t l) {
  switch (l) {
    case ::roadcast_msgs::msg::AgentBehavior_Constants::OVERSPEEDING:
      return "OVERSPEEDING";
    case ::roadcast_msgs::msg::AgentBehavior_Constants::NEUTRAL:
      return "NEUTRAL";
    case ::roadcast_msgs::msg::AgentBehavior_Constants::UNDERSPEEDING:
      return "UNDERSPEEDING";
    default:
      return "UNKNOWN";
  }
}

const char* state_name(std::uint8_t s) {
  switch (s) {
    case ::roadcast_msgs::msg::ServiceStatus_Constants::STARTING:
      return "STARTING";
    case ::roadcast_msgs::msg::ServiceStatus_Constants::RUNNING:
      return "RUNNING";
    default:
      return "STOPPING";
  }
}

template <typename T>
json header(const T& s) {
  return {{"source_id", s.source_id()}, {"stamp_ns", s.stamp_ns()}, {"sequence_number", s.sequence_number()}};
}

}  // namespace

json to_json(const ::roadcast_msgs::msg::AgentFrame& s) {
  json j = header(s);
  j["agents"] = json::array();
  for (const auto& a : s.agents()) {
    json ja = {{"id", a.id()},
               {"class", static_cast<std::uint32_t>(a.agent_class())},
               {"x_m", a.x_m()},
               {"y_m", a.y_m()},
               {"heading_rad", a.heading_rad()},
               {"length_m", a.length_m()},
               {"width_m", a.width_m()}};
    if (a.has_velocity()) {
      ja["vx_mps"] = a.vx_mps();
      ja["vy_mps"] = a.vy_mps();
    }
    j["agents"].push_back(ja);
  }
  return j;
}

json to_json(const ::roadcast_msgs::msg::TrafficGraph& s) {
  json j = header(s);
  j["mu_m"] = s.mu_m();
  j["agent_ids"] = s.agent_ids();
  j["edges"] = json::array();
  for (const auto& e : s.edges()) j["edges"].push_back({e.row_i(), e.row_j(), e.weight()});
  j["component_of_row"] = s.component_of_row();
  j["component_count"] = s.component_count();
  j["k"] = s.k();
  j["embedding"] = numbers(s.embedding());
  j["component_eigenvalues"] = numbers(s.component_eigenvalues());
  j["theta"] = numbers(s.theta());
  j["theta_rate_distinct"] = numbers(s.theta_rate_distinct());
  j["theta_rate_weighted"] = numbers(s.theta_rate_weighted());
  j["degree"] = numbers(s.degree());
  return j;
}

json to_json(const ::roadcast_msgs::msg::SpectrumForecast& s) {
  json j = header(s);
  j["method"] = s.method();
  j["step_ns"] = s.step_ns();
  j["steps"] = s.steps();
  j["k"] = s.k();
  j["agent_ids"] = s.agent_ids();
  j["agent_method"] = s.agent_method();
  j["embedding"] = numbers(s.embedding());
  j["theta_rate"] = numbers(s.theta_rate());
  return j;
}

json to_json(const ::roadcast_msgs::msg::TrajectoryForecast& s) {
  json j = header(s);
  j["method"] = s.method();
  j["step_ns"] = s.step_ns();
  j["shard_index"] = s.shard_index();
  j["shard_count"] = s.shard_count();
  j["agents"] = json::array();
  for (const auto& a : s.agents()) {
    json modes = json::array();
    for (const auto& m : a.modes()) {
      modes.push_back({{"probability", m.probability()},
                       {"mean_x_m", numbers(m.mean_x_m())},
                       {"mean_y_m", numbers(m.mean_y_m())},
                       {"sigma_x_m", numbers(m.sigma_x_m())},
                       {"sigma_y_m", numbers(m.sigma_y_m())},
                       {"rho", numbers(m.rho())},
                       {"steps_past_lanes", m.steps_past_lanes()}});
    }
    j["agents"].push_back({{"agent_id", a.agent_id()}, {"method", a.method()}, {"modes", modes}});
  }
  return j;
}

json to_json(const ::roadcast_msgs::msg::BehaviorForecast& s) {
  json j = header(s);
  j["method"] = s.method();
  j["horizon_s"] = s.horizon_s();
  j["agents"] = json::array();
  for (const auto& a : s.agents()) {
    j["agents"].push_back({{"agent_id", a.agent_id()}, {"label", label_name(a.label())}, {"theta_rate", number(a.theta_rate())}});
  }
  return j;
}

json to_json(const ::roadcast_msgs::msg::ServiceStatus& s) {
  json rejected = json::object();
  for (const auto& r : s.rejected()) rejected[r.reason()] = r.count();
  json events = json::object();
  for (const auto& e : s.events()) events[e.event()] = e.count();
  return {{"service", s.service()},
          {"instance", s.instance()},
          {"stamp_ns", s.stamp_ns()},
          {"state", state_name(s.state())},
          {"method", s.method()},
          {"frames_in", s.frames_in()},
          {"frames_out", s.frames_out()},
          {"dropped", s.dropped()},
          {"rejected", rejected},
          {"events", events},
          {"sources", s.sources()},
          {"tracked_agents", s.tracked_agents()},
          {"processing_p50_us", s.processing_p50_us()},
          {"processing_p99_us", s.processing_p99_us()}};
}

std::string summary(const ::roadcast_msgs::msg::AgentFrame& s) {
  return fmt::format("source {} seq {} agents {}", s.source_id(), s.sequence_number(), s.agents().size());
}

std::string summary(const ::roadcast_msgs::msg::TrafficGraph& s) {
  std::size_t defined = 0;
  for (const double r : s.theta_rate_distinct()) defined += std::isfinite(r);
  return fmt::format("source {} seq {} agents {} edges {} components {} theta' defined {}", s.source_id(), s.sequence_number(),
                     s.agent_ids().size(), s.edges().size(), s.component_count(), defined);
}

std::string summary(const ::roadcast_msgs::msg::SpectrumForecast& s) {
  return fmt::format("source {} seq {} method {} agents {} steps {} k {}", s.source_id(), s.sequence_number(), s.method(),
                     s.agent_ids().size(), s.steps(), s.k());
}

std::string summary(const ::roadcast_msgs::msg::TrajectoryForecast& s) {
  std::string first;
  if (!s.agents().empty() && !s.agents()[0].modes().empty()) {
    const auto& a = s.agents()[0];
    const auto& m = a.modes()[0];
    // A foreign writer's sequences need not have one length: the horizon is the last step all have.
    const std::size_t steps = std::min({m.mean_x_m().size(), m.mean_y_m().size(), m.sigma_x_m().size(), m.sigma_y_m().size()});
    if (steps > 0) {
      first = fmt::format(", agent {}: {} modes, the most likely (p {:.2f}) at the horizon ({:.1f}, {:.1f}) m +- ({:.1f}, {:.1f})",
                          a.agent_id(), a.modes().size(), m.probability(), m.mean_x_m()[steps - 1], m.mean_y_m()[steps - 1],
                          m.sigma_x_m()[steps - 1], m.sigma_y_m()[steps - 1]);
    }
  }
  return fmt::format("source {} seq {} method {} agents {}{}", s.source_id(), s.sequence_number(), s.method(), s.agents().size(), first);
}

std::string summary(const ::roadcast_msgs::msg::BehaviorForecast& s) {
  std::size_t counts[4] = {0, 0, 0, 0};
  for (const auto& a : s.agents()) ++counts[std::min<std::uint32_t>(static_cast<std::uint32_t>(a.label()), 3)];
  return fmt::format("source {} seq {} method {} agents {}: over {} neutral {} under {} unknown {}", s.source_id(), s.sequence_number(),
                     s.method(), s.agents().size(), counts[0], counts[1], counts[2], counts[3]);
}

std::string summary(const ::roadcast_msgs::msg::ServiceStatus& s) {
  std::string rejected;
  for (const auto& r : s.rejected()) rejected += fmt::format(" {}={}", r.reason(), r.count());
  std::string events;
  for (const auto& e : s.events()) events += fmt::format(" {}={}", e.event(), e.count());
  return fmt::format(
      "{} {} {} method {} in {} out {} dropped {} rejected{} events{} sources {} agents {} p50 {:.0f} us "
      "p99 {:.0f} us",
      s.service(), s.instance(), state_name(s.state()), s.method(), s.frames_in(), s.frames_out(), s.dropped(),
      rejected.empty() ? " 0" : rejected, events.empty() ? " 0" : events, s.sources(), s.tracked_agents(), s.processing_p50_us(),
      s.processing_p99_us());
}

namespace {

json vector3(const ::geometry_msgs::msg::Vector3& v) { return {{"x", v.x()}, {"y", v.y()}, {"z", v.z()}}; }

json pose_json(const ::geometry_msgs::msg::Pose& p) {
  const auto& q = p.orientation();
  return {{"position", {{"x", p.position().x()}, {"y", p.position().y()}, {"z", p.position().z()}}},
          {"orientation", {{"x", q.x()}, {"y", q.y()}, {"z", q.z()}, {"w", q.w()}}}};
}

template <typename Time>
json time_json(const Time& t) {
  return {{"sec", t.sec()}, {"nanosec", t.nanosec()}};
}

json covariance(const std::array<double, 36>& c) { return json(std::vector<double>(c.begin(), c.end())); }

}  // namespace

namespace {

// The parts an Autoware object carries whether tracked or predicted, with its .msg files' names.
template <typename Object>
json object_json(const Object& o, json kinematics) {
  json classification = json::array();
  for (const auto& c : o.classification()) classification.push_back({{"label", c.label()}, {"probability", number(c.probability())}});
  json footprint = json::array();
  for (const auto& pt : o.shape().footprint().points())
    footprint.push_back({{"x", number(pt.x())}, {"y", number(pt.y())}, {"z", number(pt.z())}});
  return {{"object_id", {{"uuid", std::vector<int>(o.object_id().uuid().begin(), o.object_id().uuid().end())}}},
          {"existence_probability", number(o.existence_probability())},
          {"classification", classification},
          {"kinematics", std::move(kinematics)},
          {"shape", {{"type", o.shape().type()}, {"footprint", {{"points", footprint}}}, {"dimensions", vector3(o.shape().dimensions())}}}};
}

json twist_json(const ::geometry_msgs::msg::TwistWithCovariance& t) {
  return {{"twist", {{"linear", vector3(t.twist().linear())}, {"angular", vector3(t.twist().angular())}}},
          {"covariance", covariance(t.covariance())}};
}

json accel_json(const ::geometry_msgs::msg::AccelWithCovariance& a) {
  return {{"accel", {{"linear", vector3(a.accel().linear())}, {"angular", vector3(a.accel().angular())}}},
          {"covariance", covariance(a.covariance())}};
}

json pose_with_covariance_json(const ::geometry_msgs::msg::PoseWithCovariance& p) {
  return {{"pose", pose_json(p.pose())}, {"covariance", covariance(p.covariance())}};
}

template <typename Message>
json header_json(const Message& s) {
  return {{"stamp", time_json(s.header().stamp())}, {"frame_id", s.header().frame_id()}};
}

}  // namespace

json to_json(const ::autoware_perception_msgs::msg::PredictedObjects& s) {
  json objects = json::array();
  for (const auto& o : s.objects()) {
    const auto& k = o.kinematics();
    json paths = json::array();
    for (const auto& p : k.predicted_paths()) {
      json poses = json::array();
      for (const auto& pose : p.path()) poses.push_back(pose_json(pose));
      paths.push_back({{"path", poses}, {"time_step", time_json(p.time_step())}, {"confidence", number(p.confidence())}});
    }
    objects.push_back(object_json(o, {{"initial_pose_with_covariance", pose_with_covariance_json(k.initial_pose_with_covariance())},
                                      {"initial_twist_with_covariance", twist_json(k.initial_twist_with_covariance())},
                                      {"initial_acceleration_with_covariance", accel_json(k.initial_acceleration_with_covariance())},
                                      {"predicted_paths", paths}}));
  }
  return {{"header", header_json(s)}, {"objects", objects}};
}

json to_json(const ::autoware_perception_msgs::msg::TrackedObjects& s) {
  json objects = json::array();
  for (const auto& o : s.objects()) {
    const auto& k = o.kinematics();
    objects.push_back(object_json(o, {{"pose_with_covariance", pose_with_covariance_json(k.pose_with_covariance())},
                                      {"twist_with_covariance", twist_json(k.twist_with_covariance())},
                                      {"acceleration_with_covariance", accel_json(k.acceleration_with_covariance())},
                                      {"orientation_availability", k.orientation_availability()},
                                      {"is_stationary", k.is_stationary()}}));
  }
  return {{"header", header_json(s)}, {"objects", objects}};
}

std::string summary(const ::autoware_perception_msgs::msg::PredictedObjects& s) {
  std::size_t paths = 0;
  for (const auto& o : s.objects()) paths += o.kinematics().predicted_paths().size();
  return fmt::format("frame {} stamp {}.{:09} objects {} paths {}", s.header().frame_id(), s.header().stamp().sec(),
                     s.header().stamp().nanosec(), s.objects().size(), paths);
}

std::string summary(const ::autoware_perception_msgs::msg::TrackedObjects& s) {
  std::size_t stationary = 0;
  for (const auto& o : s.objects()) stationary += o.kinematics().is_stationary() ? 1 : 0;
  return fmt::format("frame {} stamp {}.{:09} objects {} stationary {}", s.header().frame_id(), s.header().stamp().sec(),
                     s.header().stamp().nanosec(), s.objects().size(), stationary);
}

std::int64_t stamp_ns_of(const ::autoware_perception_msgs::msg::PredictedObjects& s) { return header_stamp_ns(s); }

std::int64_t stamp_ns_of(const ::autoware_perception_msgs::msg::TrackedObjects& s) { return header_stamp_ns(s); }

}  // namespace roadcast::steps

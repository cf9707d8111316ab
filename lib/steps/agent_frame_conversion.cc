#include "steps/agent_frame_conversion.h"

namespace roadcast::steps {

namespace wire = ::roadcast_msgs::msg::Agent_Constants;
static_assert(static_cast<std::uint8_t>(core::AgentClass::kCar) == wire::CAR &&
                  static_cast<std::uint8_t>(core::AgentClass::kTruck) == wire::TRUCK &&
                  static_cast<std::uint8_t>(core::AgentClass::kCyclist) == wire::CYCLIST &&
                  static_cast<std::uint8_t>(core::AgentClass::kPedestrian) == wire::PEDESTRIAN &&
                  static_cast<std::uint8_t>(core::AgentClass::kOther) == wire::OTHER && core::kAgentClassCount == 5,
              "the agent classes are the IDL's Agent_Constants");

core::Frame to_core_frame(const ::roadcast_msgs::msg::AgentFrame& sample) {
  core::Frame f;
  f.stamp_ns = sample.stamp_ns();
  f.sequence = sample.sequence_number();
  f.agents.reserve(sample.agents().size());
  for (const ::roadcast_msgs::msg::Agent& a : sample.agents()) {
    core::Agent c;
    c.id = a.id();
    // Any uint8 can arrive: values past the last class stay past it, for the validator to refuse.
    c.cls = static_cast<core::AgentClass>(a.agent_class());
    c.x_m = a.x_m();
    c.y_m = a.y_m();
    c.heading_rad = a.heading_rad();
    c.has_velocity = a.has_velocity();
    c.vx_mps = a.vx_mps();
    c.vy_mps = a.vy_mps();
    c.length_m = a.length_m();
    c.width_m = a.width_m();
    f.agents.push_back(c);
  }
  return f;
}

::roadcast_msgs::msg::AgentFrame to_agent_frame(const std::string& source_id, const core::Frame& frame) {
  ::roadcast_msgs::msg::AgentFrame s;
  s.source_id(source_id);
  s.stamp_ns(frame.stamp_ns);
  s.sequence_number(frame.sequence);
  s.agents().reserve(frame.agents.size());
  for (const core::Agent& c : frame.agents) {
    ::roadcast_msgs::msg::Agent a;
    a.id(c.id);
    a.agent_class(static_cast<std::uint8_t>(c.cls));
    a.x_m(c.x_m);
    a.y_m(c.y_m);
    a.heading_rad(c.heading_rad);
    a.has_velocity(c.has_velocity);
    a.vx_mps(c.vx_mps);
    a.vy_mps(c.vy_mps);
    a.length_m(c.length_m);
    a.width_m(c.width_m);
    s.agents().push_back(a);
  }
  return s;
}

}  // namespace roadcast::steps

#include "dds/agent_frame_conversion.h"

namespace roadcast::dds {

core::Frame to_core_frame(const ::roadcast::AgentFrame& sample) {
  core::Frame f;
  f.stamp_ns = sample.stamp_ns();
  f.sequence = sample.sequence_number();
  f.agents.reserve(sample.agents().size());
  for (const ::roadcast::Agent& a : sample.agents()) {
    core::Agent c;
    c.id = a.id();
    // The wire enum is a uint32: any value can arrive. Values past the last class stay past it.
    const auto code = static_cast<std::uint32_t>(a.agent_class());
    c.cls = static_cast<core::AgentClass>(code < 255 ? code : 255);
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

::roadcast::AgentFrame to_agent_frame(const std::string& source_id, const core::Frame& frame) {
  ::roadcast::AgentFrame s;
  s.source_id(source_id);
  s.stamp_ns(frame.stamp_ns);
  s.sequence_number(frame.sequence);
  s.agents().reserve(frame.agents.size());
  for (const core::Agent& c : frame.agents) {
    ::roadcast::Agent a;
    a.id(c.id);
    a.agent_class(static_cast<::roadcast::AgentClass>(c.cls));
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

}  // namespace roadcast::dds

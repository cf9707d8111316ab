#include "steps/behavior_conversion.h"

namespace roadcast::steps {

namespace wire = ::roadcast_msgs::msg::AgentBehavior_Constants;
static_assert(static_cast<std::uint8_t>(behavior::BehaviorLabel::kOverspeeding) == wire::OVERSPEEDING &&
                  static_cast<std::uint8_t>(behavior::BehaviorLabel::kNeutral) == wire::NEUTRAL &&
                  static_cast<std::uint8_t>(behavior::BehaviorLabel::kUnderspeeding) == wire::UNDERSPEEDING &&
                  static_cast<std::uint8_t>(behavior::BehaviorLabel::kUnknown) == wire::UNKNOWN,
              "the behavior labels are the IDL's AgentBehavior_Constants");

::roadcast_msgs::msg::BehaviorForecast to_behavior_message(const ::roadcast_msgs::msg::SpectrumForecast& from, const std::string& method,
                                                           const std::vector<behavior::AgentLabel>& labels) {
  return to_behavior_message(from.source_id(), from.stamp_ns(), from.sequence_number(), method,
                             static_cast<double>(from.steps()) * static_cast<double>(from.step_ns()) * 1e-9, labels);
}

::roadcast_msgs::msg::BehaviorForecast to_behavior_message(const std::string& source_id, std::int64_t stamp_ns, std::uint64_t sequence,
                                                           const std::string& method, double horizon_s,
                                                           const std::vector<behavior::AgentLabel>& labels) {
  ::roadcast_msgs::msg::BehaviorForecast m;
  m.source_id(source_id);
  m.stamp_ns(stamp_ns);
  m.sequence_number(sequence);
  m.method(method);
  m.horizon_s(horizon_s);
  for (const behavior::AgentLabel& l : labels) {
    ::roadcast_msgs::msg::AgentBehavior b;
    b.agent_id(l.agent_id);
    b.label(static_cast<std::uint8_t>(l.label));
    b.theta_rate(l.theta_rate);
    m.agents().push_back(b);
  }
  return m;
}

}  // namespace roadcast::steps

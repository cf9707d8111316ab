#include "steps/view_conversion.h"

namespace roadcast::steps {

core::Expected<std::vector<view::Edge>> graph_edges(const ::roadcast_msgs::msg::TrafficGraph& m) {
  const auto& ids = m.agent_ids();
  std::vector<view::Edge> edges;
  edges.reserve(m.edges().size());
  for (const auto& e : m.edges()) {
    if (e.row_i() >= ids.size() || e.row_j() >= ids.size()) {
      return core::Unexpected{"edge (" + std::to_string(e.row_i()) + ", " + std::to_string(e.row_j()) + ") outside the " +
                              std::to_string(ids.size()) + " rows of agent_ids"};
    }
    edges.emplace_back(ids[e.row_i()], ids[e.row_j()]);
  }
  return edges;
}

std::unordered_map<core::AgentId, behavior::BehaviorLabel> behavior_labels(const ::roadcast_msgs::msg::BehaviorForecast& m) {
  std::unordered_map<core::AgentId, behavior::BehaviorLabel> labels;
  for (const auto& a : m.agents()) {
    labels[a.agent_id()] = a.label() <= static_cast<std::uint8_t>(behavior::BehaviorLabel::kUnknown)
                               ? static_cast<behavior::BehaviorLabel>(a.label())
                               : behavior::BehaviorLabel::kUnknown;
  }
  return labels;
}

}  // namespace roadcast::steps

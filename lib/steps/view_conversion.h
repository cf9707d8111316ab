// What roadcast-view takes of rc/graph and rc/behavior: the DGG's edges by agent id and the
// behavior label of each agent (rc/agents and rc/trajectory_forecast convert as for the services).
#pragma once

#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "behavior/behavior_label.h"
#include "core/expected.h"
#include "roadcast_dds/roadcast.h"
#include "view/scene_assembly.h"

namespace roadcast::steps {

// The edges, or the error when one names a row outside agent_ids.
core::Expected<std::vector<view::Edge>> graph_edges(const ::roadcast_msgs::msg::TrafficGraph& m);
// A label outside AgentBehavior_Constants reads as UNKNOWN.
std::unordered_map<core::AgentId, behavior::BehaviorLabel> behavior_labels(const ::roadcast_msgs::msg::BehaviorForecast& m);

}  // namespace roadcast::steps

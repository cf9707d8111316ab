// The behavior stage as roadcast-behavior runs it: the paper's rule applied to the forecast
// theta' of each agent, averaged over the forecast horizon (undefined steps skipped; none defined:
// UNKNOWN).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "behavior/behavior_rule.h"
#include "behavior_config.pb.h"

namespace roadcast::behavior {

struct AgentLabel {
  std::uint64_t agent_id = 0;
  BehaviorLabel label = BehaviorLabel::kUnknown;
  double theta_rate = 0.0;  // the averaged forecast theta'; NaN when UNKNOWN
};

// theta_rate: per forecast step, per agent (as SpectrumForecast carries it).
std::vector<AgentLabel> label_agents(const std::vector<std::uint64_t>& agent_ids,
                                     const std::vector<std::vector<double>>& theta_rate, const Thresholds& thresholds);

std::string behavior_method(const config::BehaviorConfig& config);

}  // namespace roadcast::behavior

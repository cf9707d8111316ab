// The behavior stage as roadcast-behavior runs it: the paper's rule applied to the forecast
// theta' of each agent, averaged over the forecast horizon (undefined steps skipped; none defined:
// UNKNOWN).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "behavior/behavior_rule.h"
#include "behavior_config.pb.h"
#include "core/source_order.h"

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

// The stage as roadcast-behavior runs it: per-source ordering (core::SourceOrder), then the rule.
class BehaviorStage {
 public:
  BehaviorStage(const config::BehaviorConfig& config, std::size_t max_sources);

  struct Result {
    std::optional<core::RejectReason> refused;
    std::uint64_t missed_frames = 0;
    std::vector<AgentLabel> labels;
  };
  Result process(const std::string& source_id, std::int64_t stamp_ns, std::uint64_t sequence,
                 const std::vector<std::uint64_t>& agent_ids, const std::vector<std::vector<double>>& theta_rate);
  const std::string& method() const { return method_; }
  const Thresholds& thresholds() const { return thresholds_; }

 private:
  Thresholds thresholds_;
  std::string method_;
  core::SourceOrder order_;
};

}  // namespace roadcast::behavior

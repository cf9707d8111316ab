// The paper's rule as roadcast-behavior runs it on rc/spectrum_forecast: the rule applied to the
// forecast theta' of each agent, averaged over the forecast horizon (undefined steps skipped; none defined:
// UNKNOWN).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "behavior/behavior_label.h"
#include "behavior/behavior_rule.h"
#include "behavior_config.pb.h"

#include "core/source_table.h"
#include "core/stage_result.h"
#include "forecast_service_config.pb.h"

namespace roadcast::behavior {

// theta_rate: per forecast step, per agent (as SpectrumForecast carries it).
std::vector<AgentLabel> label_agents(const std::vector<std::uint64_t>& agent_ids, const std::vector<std::vector<double>>& theta_rate,
                                     const Thresholds& thresholds);

std::string behavior_method(const config::BehaviorConfig& config);

// The stage as roadcast-behavior runs it: per-source order, resets and evictions
// (core::SourceTable; it keeps no other state per source), a bound on the agents per sample
// (too_many_agents), then the rule.
class ThetaRuleStage {
 public:
  ThetaRuleStage(const config::BehaviorServiceConfig& config, core::ServiceEventSink events = {},
                 core::ReceiverClock clock = core::steady_now_ns);

  // The output: a label per agent, in the sample's order.
  using Result = core::StageResult<std::vector<AgentLabel>>;
  Result process(const std::string& source_id, std::int64_t stamp_ns, std::uint64_t sequence, const std::vector<std::uint64_t>& agent_ids,
                 const std::vector<std::vector<double>>& theta_rate);
  // A sample that did not convert (malformed_sample): not counted again as missed.
  void note_refused(const std::string& source_id, std::uint64_t sequence) { sources_.note_refused(source_id, sequence); }
  void evict_idle() { sources_.evict_idle(); }
  std::size_t sources() const { return sources_.size(); }
  const std::string& method() const { return method_; }
  const Thresholds& thresholds() const { return thresholds_; }

 private:
  Thresholds thresholds_;
  std::string method_;
  std::size_t max_agents_;
  core::SourceTable<std::monostate> sources_;
};

}  // namespace roadcast::behavior

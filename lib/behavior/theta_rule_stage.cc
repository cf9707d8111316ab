#include "behavior/theta_rule_stage.h"

#include <cmath>
#include <limits>

namespace roadcast::behavior {

std::vector<AgentLabel> label_agents(const std::vector<std::uint64_t>& ids, const std::vector<std::vector<double>>& rates,
                                     const Thresholds& thresholds) {
  std::vector<AgentLabel> out;
  out.reserve(ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) {
    double sum = 0.0;
    int defined = 0;
    for (const auto& step : rates) {
      if (i < step.size() && std::isfinite(step[i])) {
        sum += step[i];
        ++defined;
      }
    }
    const std::optional<double> rate = defined > 0 ? std::optional<double>(sum / defined) : std::nullopt;
    out.push_back({ids[i], classify(rate, thresholds), rate.value_or(std::numeric_limits<double>::quiet_NaN())});
  }
  return out;
}

std::string behavior_method(const config::BehaviorConfig& config) {
  return "theta-rule-" + config::BehaviorConfig::ThetaVariant_Name(config.variant());
}

ThetaRuleStage::ThetaRuleStage(const config::BehaviorServiceConfig& config, core::ServiceEventSink events, core::ReceiverClock clock)
    : thresholds_{config.behavior().lambda1(), config.behavior().lambda2()},
      method_(behavior_method(config.behavior())),
      max_agents_(config.max_agents()),
      sources_(
          config.sources(), [] { return std::monostate(); }, std::move(events), std::move(clock)) {}

ThetaRuleStage::Result ThetaRuleStage::process(const std::string& source_id, std::int64_t stamp_ns, std::uint64_t sequence,
                                               const std::vector<std::uint64_t>& agent_ids,
                                               const std::vector<std::vector<double>>& theta_rate) {
  return sources_.run<std::vector<AgentLabel>>(
      source_id, stamp_ns, sequence,
      [&](core::ValidationResult& validation) {
        if (agent_ids.size() <= max_agents_) return true;
        validation.refuse(core::RejectReason::kTooManyAgents,
                          std::to_string(agent_ids.size()) + " agents, limit " + std::to_string(max_agents_));
        return false;
      },
      [&](std::monostate&, Result& r) { r.output = label_agents(agent_ids, theta_rate, thresholds_); },
      [](const std::monostate&) { return std::size_t{0}; });  // it keeps no agents
}

}  // namespace roadcast::behavior

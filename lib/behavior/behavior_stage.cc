#include "behavior/behavior_stage.h"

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

}  // namespace roadcast::behavior

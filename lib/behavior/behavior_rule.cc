#include "behavior/behavior_rule.h"

namespace roadcast::behavior {

BehaviorLabel classify(std::optional<double> theta_rate, const Thresholds& t) {
  if (!theta_rate) return BehaviorLabel::kUnknown;
  if (*theta_rate > t.lambda1) return BehaviorLabel::kOverspeeding;
  if (*theta_rate < t.lambda2) return BehaviorLabel::kUnderspeeding;
  return BehaviorLabel::kNeutral;
}

}  // namespace roadcast::behavior

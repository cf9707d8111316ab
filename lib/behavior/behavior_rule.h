// The paper's rule: overspeeding if theta' > lambda1, underspeeding if theta' < lambda2, else
// neutral.
#pragma once

#include <optional>

#include "behavior/behavior_label.h"

namespace roadcast::behavior {

struct Thresholds {
  double lambda1 = 0.0;  // overspeeding above
  double lambda2 = 0.0;  // underspeeding below; lambda2 <= lambda1
};

BehaviorLabel classify(std::optional<double> theta_rate, const Thresholds& t);

}  // namespace roadcast::behavior

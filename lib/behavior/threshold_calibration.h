// Calibration of lambda1 and lambda2 from labelled theta' values, as the paper sets them from
// ground-truth labels: the pair that maximises weighted accuracy on a training split.
#pragma once

#include <vector>

#include "behavior/behavior_label.h"
#include "behavior/behavior_rule.h"

namespace roadcast::behavior {

struct LabelledRate {
  double theta_rate = 0.0;
  BehaviorLabel truth = BehaviorLabel::kNeutral;
};

struct Calibration {
  Thresholds thresholds;
  double weighted_accuracy = 0.0;  // on the calibration data itself
};

// Candidates are the midpoints between consecutive distinct rates, evenly thinned to
// max_candidates; every pair lambda2 <= lambda1 is scored exactly with prefix counts (O(C^2)).
// Throws on empty input.
Calibration calibrate_thresholds(const std::vector<LabelledRate>& samples, int max_candidates = 1024);

}  // namespace roadcast::behavior

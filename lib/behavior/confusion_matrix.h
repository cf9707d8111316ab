// Confusion matrix over the three behavior classes and the weighted accuracy of the paper.
//
// "Weighted accuracy" is read as the mean of the per-class recalls over the classes present in the
// truth (balanced accuracy): plain accuracy would reward labelling everyone neutral.
#pragma once

#include <array>
#include <cstdint>

#include "behavior/behavior_label.h"

namespace roadcast::behavior {

class ConfusionMatrix {
 public:
  // Unknown predictions count as wrong; an unknown truth is not counted.
  void add(BehaviorLabel truth, BehaviorLabel predicted);
  std::int64_t count(BehaviorLabel truth, BehaviorLabel predicted) const;
  std::int64_t total() const;
  double weighted_accuracy() const;

 private:
  // [truth][predicted], predicted index 3 = unknown
  std::array<std::array<std::int64_t, 4>, kBehaviorClassCount> counts_{};
};

}  // namespace roadcast::behavior

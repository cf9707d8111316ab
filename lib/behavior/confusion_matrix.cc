#include "behavior/confusion_matrix.h"

namespace roadcast::behavior {

void ConfusionMatrix::add(BehaviorLabel truth, BehaviorLabel predicted) {
  const auto t = static_cast<std::size_t>(truth);
  if (t >= kBehaviorClassCount) return;
  ++counts_[t][static_cast<std::size_t>(predicted)];
}

std::int64_t ConfusionMatrix::count(BehaviorLabel truth, BehaviorLabel predicted) const {
  const auto t = static_cast<std::size_t>(truth);
  return t < kBehaviorClassCount ? counts_[t][static_cast<std::size_t>(predicted)] : 0;
}

std::int64_t ConfusionMatrix::total() const {
  std::int64_t sum = 0;
  for (const auto& row : counts_) {
    for (const auto c : row) sum += c;
  }
  return sum;
}

double ConfusionMatrix::weighted_accuracy() const {
  double recall_sum = 0.0;
  int classes = 0;
  for (std::size_t t = 0; t < counts_.size(); ++t) {
    std::int64_t row = 0;
    for (const auto c : counts_[t]) row += c;
    if (row == 0) continue;
    recall_sum += static_cast<double>(counts_[t][t]) / static_cast<double>(row);
    ++classes;
  }
  return classes > 0 ? recall_sum / classes : 0.0;
}

}  // namespace roadcast::behavior

#include "nn/softmax.h"

#include <cmath>
#include <stdexcept>

namespace roadcast::nn {

Eigen::MatrixXd softmax(const Eigen::MatrixXd& logits) {
  Eigen::MatrixXd p = (logits.rowwise() - logits.colwise().maxCoeff()).array().exp().matrix();
  p.array().rowwise() /= p.colwise().sum().array();
  return p;
}

double cross_entropy(const Eigen::MatrixXd& logits, const std::vector<int>& labels, Eigen::MatrixXd& dlogits,
                     const std::vector<double>& class_weights) {
  if (static_cast<Eigen::Index>(labels.size()) != logits.cols()) throw std::invalid_argument("cross_entropy: one label per column");
  if (!class_weights.empty() && static_cast<Eigen::Index>(class_weights.size()) != logits.rows()) {
    throw std::invalid_argument("cross_entropy: one class weight per row");
  }
  dlogits = softmax(logits);
  double total = 0, weight_sum = 0;
  for (Eigen::Index j = 0; j < logits.cols(); ++j) {
    const int label = labels[static_cast<std::size_t>(j)];
    if (label < 0 || label >= logits.rows()) throw std::invalid_argument("cross_entropy: label out of range");
    const double w = class_weights.empty() ? 1.0 : class_weights[static_cast<std::size_t>(label)];
    total -= w * std::log(std::max(dlogits(label, j), 1e-300));
    dlogits(label, j) -= 1.0;
    dlogits.col(j) *= w;
    weight_sum += w;
  }
  if (!(weight_sum > 0)) throw std::invalid_argument("cross_entropy: the labels' weights sum to zero");
  dlogits /= weight_sum;
  return total / weight_sum;
}

}  // namespace roadcast::nn

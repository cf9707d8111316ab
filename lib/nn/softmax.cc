#include "nn/softmax.h"

#include <cmath>
#include <stdexcept>

namespace roadcast::nn {

Eigen::MatrixXd softmax(const Eigen::MatrixXd& logits) {
  Eigen::MatrixXd p = (logits.rowwise() - logits.colwise().maxCoeff()).array().exp().matrix();
  p.array().rowwise() /= p.colwise().sum().array();
  return p;
}

double cross_entropy(const Eigen::MatrixXd& logits, const std::vector<int>& labels, Eigen::MatrixXd& dlogits) {
  if (static_cast<Eigen::Index>(labels.size()) != logits.cols()) throw std::invalid_argument("cross_entropy: one label per column");
  dlogits = softmax(logits);
  const double per_sample = 1.0 / static_cast<double>(labels.size());
  double total = 0;
  for (Eigen::Index j = 0; j < logits.cols(); ++j) {
    const int label = labels[static_cast<std::size_t>(j)];
    if (label < 0 || label >= logits.rows()) throw std::invalid_argument("cross_entropy: label out of range");
    total -= std::log(std::max(dlogits(label, j), 1e-300));
    dlogits(label, j) -= 1.0;
  }
  dlogits *= per_sample;
  return total * per_sample;
}

}  // namespace roadcast::nn

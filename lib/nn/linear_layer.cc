#include "nn/linear_layer.h"

#include <cmath>
#include <stdexcept>

namespace roadcast::nn {

LinearLayer::LinearLayer(int input_size, int output_size, std::mt19937_64& rng, const std::string& name)
    : a_(name + ".A", output_size, input_size), b_(name + ".b", output_size, 1) {
  if (input_size < 1 || output_size < 1) throw std::invalid_argument("LinearLayer: sizes must be positive");
  init_uniform(a_, 1.0 / std::sqrt(static_cast<double>(input_size)), rng);
}

Eigen::MatrixXd LinearLayer::forward(const Eigen::MatrixXd& x) const {
  Eigen::MatrixXd y = a_.value * x;
  y.colwise() += b_.value.col(0);
  return y;
}

Eigen::MatrixXd LinearLayer::backward(const Eigen::MatrixXd& x, const Eigen::MatrixXd& dy) {
  a_.grad.noalias() += dy * x.transpose();
  b_.grad += dy.rowwise().sum();
  return a_.value.transpose() * dy;
}

}  // namespace roadcast::nn

// y = A x + b over a batch (columns), with its backward pass.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "nn/parameter.h"

namespace roadcast::nn {

class LinearLayer {
 public:
  // Parameters are named name.A and name.b.
  LinearLayer(int input_size, int output_size, std::mt19937_64& rng, const std::string& name = "linear");
  Eigen::MatrixXd forward(const Eigen::MatrixXd& x) const;
  // Accumulates parameter gradients for input x and upstream dy; returns dLoss/dx.
  Eigen::MatrixXd backward(const Eigen::MatrixXd& x, const Eigen::MatrixXd& dy);
  std::vector<Parameter*> parameters() { return {&a_, &b_}; }
  const Eigen::MatrixXd& a() const { return a_.value; }
  const Eigen::MatrixXd& b() const { return b_.value; }
  int input_size() const { return static_cast<int>(a_.value.cols()); }
  int output_size() const { return static_cast<int>(a_.value.rows()); }

 private:
  Parameter a_, b_;
};

}  // namespace roadcast::nn

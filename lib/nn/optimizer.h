// Optimizers over a set of parameters (Adam; RMSprop, as the paper's code used) and gradient
// clipping by global norm.
#pragma once

#include <vector>

#include "nn/parameter.h"

namespace roadcast::nn {

// Scales all gradients so their global L2 norm is at most max_norm; returns the norm before.
double clip_gradients(const std::vector<Parameter*>& params, double max_norm);

class Optimizer {
 public:
  virtual ~Optimizer() = default;
  // Applies the gradients, then zeroes them.
  virtual void step() = 0;
};

class Adam : public Optimizer {
 public:
  Adam(std::vector<Parameter*> params, double learning_rate = 1e-3, double beta1 = 0.9, double beta2 = 0.999,
       double epsilon = 1e-8);
  void step() override;

 private:
  std::vector<Parameter*> params_;
  double lr_, beta1_, beta2_, eps_;
  std::vector<Eigen::MatrixXd> m_, v_;
  long t_ = 0;
};

class RmsProp : public Optimizer {
 public:
  RmsProp(std::vector<Parameter*> params, double learning_rate = 1e-3, double decay = 0.9, double epsilon = 1e-8);
  void step() override;

 private:
  std::vector<Parameter*> params_;
  double lr_, decay_, eps_;
  std::vector<Eigen::MatrixXd> mean_square_;
};

}  // namespace roadcast::nn

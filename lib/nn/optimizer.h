// Optimizers over a set of parameters (Adam; RMSprop, as the paper's code used) and gradient
// clipping by global norm.
#pragma once

#include <vector>

#include "model.pb.h"
#include "nn/parameter.h"

namespace roadcast::nn {

// Scales all gradients so their global L2 norm is at most max_norm; returns the norm before.
double clip_gradients(const std::vector<Parameter*>& params, double max_norm);

class Optimizer {
 public:
  virtual ~Optimizer() = default;
  // Applies the gradients, then zeroes them.
  virtual void step() = 0;
  void set_learning_rate(double learning_rate) { lr_ = learning_rate; }
  // The moments and step count, so a resumed training continues exactly (tensors named
  // "<parameter>/<moment>"). load_state throws std::runtime_error when the state does not fit.
  void save_state(model::TrainingState& state) const;
  void load_state(const model::TrainingState& state);

 protected:
  Optimizer(std::vector<Parameter*> params, double learning_rate, int moments);
  std::vector<Parameter*> params_;
  double lr_;
  long t_ = 0;
  // moments_[m][k]: moment m of parameter k.
  std::vector<std::vector<Eigen::MatrixXd>> moments_;
};

class Adam : public Optimizer {
 public:
  Adam(std::vector<Parameter*> params, double learning_rate = 1e-3, double beta1 = 0.9, double beta2 = 0.999, double epsilon = 1e-8);
  void step() override;

 private:
  double beta1_, beta2_, eps_;
};

class RmsProp : public Optimizer {
 public:
  RmsProp(std::vector<Parameter*> params, double learning_rate = 1e-3, double decay = 0.9, double epsilon = 1e-8);
  void step() override;

 private:
  double decay_, eps_;
};

}  // namespace roadcast::nn

#include "nn/optimizer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace roadcast::nn {

double clip_gradients(const std::vector<Parameter*>& params, double max_norm) {
  double sq = 0.0;
  for (const Parameter* p : params) sq += p->grad.squaredNorm();
  const double norm = std::sqrt(sq);
  if (norm > max_norm && norm > 0) {
    for (Parameter* p : params) p->grad *= max_norm / norm;
  }
  return norm;
}

Optimizer::Optimizer(std::vector<Parameter*> params, double learning_rate, int moments)
    : params_(std::move(params)), lr_(learning_rate), moments_(static_cast<std::size_t>(moments)) {
  for (auto& m : moments_) {
    for (const Parameter* p : params_) m.push_back(Eigen::MatrixXd::Zero(p->value.rows(), p->value.cols()));
  }
}

void Optimizer::save_state(model::TrainingState& state) const {
  state.clear_optimizer_state();
  state.set_optimizer_steps(static_cast<std::uint64_t>(t_));
  for (std::size_t m = 0; m < moments_.size(); ++m) {
    for (std::size_t k = 0; k < params_.size(); ++k) {
      const Eigen::MatrixXd& v = moments_[m][k];
      model::Tensor* t = state.add_optimizer_state();
      t->set_name(params_[k]->name + "/" + std::to_string(m));
      t->set_rows(static_cast<std::uint32_t>(v.rows()));
      t->set_cols(static_cast<std::uint32_t>(v.cols()));
      t->mutable_values()->Add(v.data(), v.data() + v.size());
    }
  }
}

void Optimizer::load_state(const model::TrainingState& state) {
  if (static_cast<std::size_t>(state.optimizer_state_size()) != moments_.size() * params_.size()) {
    throw std::runtime_error("checkpoint: its optimizer state has " + std::to_string(state.optimizer_state_size()) +
                             " tensors, this optimizer " + std::to_string(moments_.size() * params_.size()));
  }
  int i = 0;
  for (std::size_t m = 0; m < moments_.size(); ++m) {
    for (std::size_t k = 0; k < params_.size(); ++k, ++i) {
      const model::Tensor& t = state.optimizer_state(i);
      Eigen::MatrixXd& v = moments_[m][k];
      if (t.name() != params_[k]->name + "/" + std::to_string(m) || t.rows() != v.rows() || t.cols() != v.cols() ||
          t.values_size() != v.size()) {
        throw std::runtime_error("checkpoint: optimizer tensor '" + t.name() + "' does not fit parameter '" + params_[k]->name + "'");
      }
      std::copy(t.values().begin(), t.values().end(), v.data());
    }
  }
  t_ = static_cast<long>(state.optimizer_steps());
}

Adam::Adam(std::vector<Parameter*> params, double learning_rate, double beta1, double beta2, double epsilon)
    : Optimizer(std::move(params), learning_rate, 2), beta1_(beta1), beta2_(beta2), eps_(epsilon) {}

void Adam::step() {
  ++t_;
  const double c1 = 1.0 - std::pow(beta1_, static_cast<double>(t_));
  const double c2 = 1.0 - std::pow(beta2_, static_cast<double>(t_));
  for (std::size_t k = 0; k < params_.size(); ++k) {
    Parameter& p = *params_[k];
    Eigen::MatrixXd& m = moments_[0][k];
    Eigen::MatrixXd& v = moments_[1][k];
    m = beta1_ * m + (1.0 - beta1_) * p.grad;
    v = beta2_ * v + (1.0 - beta2_) * p.grad.cwiseAbs2();
    p.value.array() -= lr_ * (m.array() / c1) / ((v.array() / c2).sqrt() + eps_);
    p.zero_grad();
  }
}

RmsProp::RmsProp(std::vector<Parameter*> params, double learning_rate, double decay, double epsilon)
    : Optimizer(std::move(params), learning_rate, 1), decay_(decay), eps_(epsilon) {}

void RmsProp::step() {
  ++t_;
  for (std::size_t k = 0; k < params_.size(); ++k) {
    Parameter& p = *params_[k];
    Eigen::MatrixXd& mean_square = moments_[0][k];
    mean_square = decay_ * mean_square + (1.0 - decay_) * p.grad.cwiseAbs2();
    p.value.array() -= lr_ * p.grad.array() / (mean_square.array().sqrt() + eps_);
    p.zero_grad();
  }
}

}  // namespace roadcast::nn

#include "nn/optimizer.h"

#include <cmath>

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

Adam::Adam(std::vector<Parameter*> params, double learning_rate, double beta1, double beta2, double epsilon)
    : params_(std::move(params)), lr_(learning_rate), beta1_(beta1), beta2_(beta2), eps_(epsilon) {
  for (const Parameter* p : params_) {
    m_.push_back(Eigen::MatrixXd::Zero(p->value.rows(), p->value.cols()));
    v_.push_back(Eigen::MatrixXd::Zero(p->value.rows(), p->value.cols()));
  }
}

void Adam::step() {
  ++t_;
  const double c1 = 1.0 - std::pow(beta1_, static_cast<double>(t_));
  const double c2 = 1.0 - std::pow(beta2_, static_cast<double>(t_));
  for (std::size_t k = 0; k < params_.size(); ++k) {
    Parameter& p = *params_[k];
    m_[k] = beta1_ * m_[k] + (1.0 - beta1_) * p.grad;
    v_[k] = beta2_ * v_[k] + (1.0 - beta2_) * p.grad.cwiseAbs2();
    p.value.array() -= lr_ * (m_[k].array() / c1) / ((v_[k].array() / c2).sqrt() + eps_);
    p.zero_grad();
  }
}

RmsProp::RmsProp(std::vector<Parameter*> params, double learning_rate, double decay, double epsilon)
    : params_(std::move(params)), lr_(learning_rate), decay_(decay), eps_(epsilon) {
  for (const Parameter* p : params_) mean_square_.push_back(Eigen::MatrixXd::Zero(p->value.rows(), p->value.cols()));
}

void RmsProp::step() {
  for (std::size_t k = 0; k < params_.size(); ++k) {
    Parameter& p = *params_[k];
    mean_square_[k] = decay_ * mean_square_[k] + (1.0 - decay_) * p.grad.cwiseAbs2();
    p.value.array() -= lr_ * p.grad.array() / (mean_square_[k].array().sqrt() + eps_);
    p.zero_grad();
  }
}

}  // namespace roadcast::nn

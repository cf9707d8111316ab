// An LSTM layer over a batch of sequences, with backpropagation through time.
//
// Per step t, for the whole batch at once (columns are sequences):
//   z = W x_t + U h_{t-1} + b          one product for all four gates, rows [i; f; g; o]
//   i, f, o = sigmoid(.), g = tanh(.)
//   c_t = f * c_{t-1} + i * g,  h_t = o * tanh(c_t)
// W x_t is computed for all steps in one product before the recurrence.
#pragma once

#include <functional>
#include <random>
#include <string>
#include <vector>

#include "nn/parameter.h"

namespace roadcast::nn {

class LstmLayer {
 public:
  // Parameters are named name.W, name.U, name.b (model files store them by name).
  LstmLayer(int input_size, int hidden_size, std::mt19937_64& rng, const std::string& name = "lstm");

  int input_size() const { return input_size_; }
  int hidden_size() const { return hidden_size_; }

  struct State {
    Eigen::MatrixXd h;  // hidden x batch
    Eigen::MatrixXd c;
  };
  State zero_state(Eigen::Index batch) const;

  // inputs[t]: input x batch. Returns h_t for every step; keeps what backward needs.
  std::vector<Eigen::MatrixXd> forward(const std::vector<Eigen::MatrixXd>& inputs, const State& initial);
  // The same input at each of `steps` steps (a decoder fed one context): W x is computed once.
  // backward then returns dLoss/dx per step, as for forward.
  std::vector<Eigen::MatrixXd> forward_repeated(const Eigen::MatrixXd& input, int steps, const State& initial);
  const State& final_state() const { return final_; }

  // dh[t]: dLoss/dh_t from above for every step; dfinal: dLoss/d(final h, c) (e.g. from a decoder
  // that started from it). Accumulates parameter gradients; returns dLoss/dx_t, and sets
  // dinitial to dLoss/d(initial h, c).
  std::vector<Eigen::MatrixXd> backward(const std::vector<Eigen::MatrixXd>& dh, const State& dfinal, State& dinitial);

  std::vector<Parameter*> parameters() { return {&w_, &u_, &b_}; }
  const Eigen::MatrixXd& w() const { return w_.value; }
  const Eigen::MatrixXd& u() const { return u_.value; }
  const Eigen::MatrixXd& b() const { return b_.value; }

 private:
  // The recurrence over `steps` steps, wx(t) being W x_t for the whole batch.
  std::vector<Eigen::MatrixXd> recur(std::size_t steps, const std::function<Eigen::Ref<const Eigen::MatrixXd>(std::size_t)>& wx,
                                     const State& initial);

  int input_size_;
  int hidden_size_;
  Parameter w_, u_, b_;
  // Forward cache, per step.
  std::vector<Eigen::MatrixXd> x_, gates_, c_, tanh_c_, h_prev_, c_prev_;
  State final_;
};

}  // namespace roadcast::nn

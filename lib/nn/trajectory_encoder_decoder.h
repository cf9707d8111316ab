// Stream 1's network: an LSTM encoder over the observed steps, an LSTM decoder over the future
// steps (fed the encoder's final hidden state at every step, as in CS-LSTM), and a linear head to
// the five raw outputs of a bivariate Gaussian per future step. Inputs and outputs are in the
// agent-centric frame; the caller transforms (forecast::AgentFrameTransform).
#pragma once

#include <random>
#include <vector>

#include "nn/linear_layer.h"
#include "nn/lstm_layer.h"

namespace roadcast::nn {

class TrajectoryEncoderDecoder {
 public:
  TrajectoryEncoderDecoder(int input_size, int hidden_size, int predicted_steps, std::mt19937_64& rng);

  // observed[t]: input_size x batch. Returns raw[s]: 5 x batch for each future step s.
  std::vector<Eigen::MatrixXd> forward(const std::vector<Eigen::MatrixXd>& observed);
  // draw[s]: dLoss/draw[s]. Accumulates every parameter's gradient.
  void backward(const std::vector<Eigen::MatrixXd>& draw);

  std::vector<Parameter*> parameters();
  int predicted_steps() const { return predicted_steps_; }

 private:
  int predicted_steps_;
  LstmLayer encoder_;
  LstmLayer decoder_;
  LinearLayer head_;
  std::vector<Eigen::MatrixXd> decoded_;  // decoder hidden states of the last forward
  Eigen::Index batch_ = 0;
};

}  // namespace roadcast::nn

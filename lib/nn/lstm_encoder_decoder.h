// Both streams' network: an LSTM encoder over the observed steps, an LSTM decoder over the future
// steps (fed the encoder's final hidden state at every step, as in CS-LSTM), and a linear head per
// future step: stream 1's five raw outputs of a bivariate Gaussian, stream 2's k spectral
// coordinates. What the inputs and outputs mean is the caller's (learned::Stream1Model, ...).
#pragma once

#include <random>
#include <vector>

#include "nn/linear_layer.h"
#include "nn/lstm_layer.h"

namespace roadcast::nn {

class LstmEncoderDecoder {
 public:
  LstmEncoderDecoder(int input_size, int hidden_size, int predicted_steps, std::mt19937_64& rng, int output_size = 5);

  // observed[t]: input_size x batch. Returns raw[s]: output_size x batch for each future step s.
  std::vector<Eigen::MatrixXd> forward(const std::vector<Eigen::MatrixXd>& observed);
  // draw[s]: dLoss/draw[s]. Accumulates every parameter's gradient.
  void backward(const std::vector<Eigen::MatrixXd>& draw);

  std::vector<Parameter*> parameters();
  int predicted_steps() const { return predicted_steps_; }
  const LstmLayer& encoder() const { return encoder_; }
  const LstmLayer& decoder() const { return decoder_; }
  const LinearLayer& head() const { return head_; }

 private:
  int predicted_steps_;
  LstmLayer encoder_;
  LstmLayer decoder_;
  LinearLayer head_;
  std::vector<Eigen::MatrixXd> decoded_;  // decoder hidden states of the last forward
  Eigen::Index batch_ = 0;
};

}  // namespace roadcast::nn

// Stream 2: per agent, the LSTM encoder-decoder from its k spectral coordinates over the observed
// frames to the same over the future frames (the per-agent form: independent of the agent count).
// Trained on the squared error; persistence (the last observed coordinates held) is its baseline.
// Either decoder (nn::DecoderKind).
// Model files of kind "stream2-lstm-encoder-decoder".
#pragma once

#include <memory>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "model.pb.h"
#include "nn/lstm_encoder_decoder.h"

namespace roadcast::inference {

inline constexpr const char* kStream2Kind = "stream2-lstm-encoder-decoder";

struct Stream2Sample {
  Eigen::MatrixXd observed;  // k x observed_steps
  Eigen::MatrixXd future;    // k x predicted_steps
};

class Stream2Model {
 public:
  Stream2Model(int k, int observed_steps, int predicted_steps, double step_s, int hidden_size, nn::DecoderKind decoder, std::uint64_t seed);
  static Stream2Model from_file(const model::ModelFile& file);
  model::ModelFile to_file();

  // Per future step, k x batch: the forecast coordinates.
  std::vector<Eigen::MatrixXd> forward(const std::vector<const Eigen::MatrixXd*>& observed);
  void backward(const std::vector<Eigen::MatrixXd>& d_output);
  std::vector<nn::Parameter*> parameters() { return network_->parameters(); }

  int k() const { return k_; }
  int observed_steps() const { return observed_steps_; }
  int predicted_steps() const { return predicted_steps_; }
  double step_s() const { return step_s_; }
  int hidden_size() const { return hidden_size_; }
  nn::DecoderKind decoder() const { return network_->shape().decoder; }
  const nn::LstmEncoderDecoder& network() const { return *network_; }

 private:
  int k_, observed_steps_, predicted_steps_;
  double step_s_;
  int hidden_size_;
  std::mt19937_64 rng_;
  std::unique_ptr<nn::LstmEncoderDecoder> network_;
};

}  // namespace roadcast::inference

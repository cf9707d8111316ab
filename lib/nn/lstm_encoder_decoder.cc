#include "nn/lstm_encoder_decoder.h"

#include <stdexcept>

namespace roadcast::nn {

LstmEncoderDecoder::LstmEncoderDecoder(int input_size, int hidden_size, int predicted_steps, std::mt19937_64& rng,
                                       int output_size)
    : predicted_steps_(predicted_steps),
      encoder_(input_size, hidden_size, rng, "encoder"),
      decoder_(hidden_size, hidden_size, rng, "decoder"),
      head_(hidden_size, output_size, rng, "head") {
  if (predicted_steps < 1) throw std::invalid_argument("LstmEncoderDecoder: predicted_steps must be positive");
}

std::vector<Eigen::MatrixXd> LstmEncoderDecoder::forward(const std::vector<Eigen::MatrixXd>& observed) {
  if (observed.empty()) throw std::invalid_argument("LstmEncoderDecoder: no observed steps");
  batch_ = observed.front().cols();
  encoder_.forward(observed, encoder_.zero_state(batch_));
  decoded_ = decoder_.forward_repeated(encoder_.final_state().h, predicted_steps_, decoder_.zero_state(batch_));
  std::vector<Eigen::MatrixXd> raw;
  raw.reserve(decoded_.size());
  for (const Eigen::MatrixXd& h : decoded_) raw.push_back(head_.forward(h));
  return raw;
}

void LstmEncoderDecoder::backward(const std::vector<Eigen::MatrixXd>& draw) {
  std::vector<Eigen::MatrixXd> dh(decoded_.size());
  for (std::size_t s = 0; s < decoded_.size(); ++s) dh[s] = head_.backward(decoded_[s], draw[s]);
  LstmLayer::State ddecoder_init;
  const std::vector<Eigen::MatrixXd> dcontext = decoder_.backward(dh, decoder_.zero_state(batch_), ddecoder_init);
  // The context is the encoder's final h at every decoder step: its gradient is their sum.
  LstmLayer::State dfinal = encoder_.zero_state(batch_);
  for (const Eigen::MatrixXd& d : dcontext) dfinal.h += d;
  LstmLayer::State dencoder_init;
  encoder_.backward({}, dfinal, dencoder_init);
}

std::vector<Parameter*> LstmEncoderDecoder::parameters() {
  std::vector<Parameter*> p = encoder_.parameters();
  for (Parameter* q : decoder_.parameters()) p.push_back(q);
  for (Parameter* q : head_.parameters()) p.push_back(q);
  return p;
}

}  // namespace roadcast::nn

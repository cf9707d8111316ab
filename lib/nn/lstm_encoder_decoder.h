// Both streams' network: an LSTM encoder over the observed steps, then one of two decoders of its
// final hidden state h:
//   - recurrent: an LSTM over the future steps (fed h at every step, as in CS-LSTM) and a linear
//     head per step (both streams' decoder before the direct head replaced it; still a choice);
//   - direct: one linear head from h to every future step's outputs at once (MTP-style), which costs
//     one product instead of a recurrence over the horizon (both streams' default).
// An optional summary head maps h to outputs that are not per step (stream 1's mode logits).
// With a context (direct decoder only): inputs that are not a sequence (stream 1's lanes) enter
// beside h: the heads read [h; relu(C x + c)], a ReLU layer over the context x. (The heads once
// read x itself too: three times the heads' arithmetic at stream 1's 66 lane inputs, for no
// better forecasts; docs/lanes-in-stream1.md.) The heads' weights on the context start at zero.
// What the inputs and outputs mean is the caller's (inference::Stream1Model, ...).
#pragma once

#include <optional>
#include <random>
#include <string>
#include <vector>

#include "nn/linear_layer.h"
#include "nn/lstm_layer.h"

namespace roadcast::nn {

enum class DecoderKind { kRecurrent, kDirect };

// A decoder's name in model files (model.proto Architecture.decoder): "recurrent" or "direct";
// decoder_of_name of any other name is none.
const char* decoder_name(DecoderKind decoder);
std::optional<DecoderKind> decoder_of_name(const std::string& name);

struct EncoderDecoderShape {
  int input_size = 1;
  int hidden_size = 1;
  int predicted_steps = 1;
  int output_size = 5;  // outputs per future step
  DecoderKind decoder = DecoderKind::kRecurrent;
  int summary_size = 0;         // outputs of the summary head; 0: none
  int context_size = 0;         // context inputs beside the sequence; 0: none
  int context_hidden_size = 0;  // the ReLU layer over them (with a context, positive)
};

class LstmEncoderDecoder {
 public:
  LstmEncoderDecoder(const EncoderDecoderShape& shape, std::mt19937_64& rng);

  // observed[t]: input_size x batch; context: context_size x batch (empty without a context).
  // Returns raw[s]: output_size x batch for each future step s; the summary head's outputs are in
  // summary() until the next call.
  std::vector<Eigen::MatrixXd> forward(const std::vector<Eigen::MatrixXd>& observed, const Eigen::MatrixXd& context = {});
  const Eigen::MatrixXd& summary() const { return summary_; }
  // draw[s]: dLoss/draw[s]; dsummary: dLoss/dsummary() (summary_size x batch, or empty without a
  // summary head). Accumulates every parameter's gradient.
  void backward(const std::vector<Eigen::MatrixXd>& draw, const Eigen::MatrixXd& dsummary = {});

  std::vector<Parameter*> parameters();
  const EncoderDecoderShape& shape() const { return shape_; }
  int predicted_steps() const { return shape_.predicted_steps; }
  const LstmLayer& encoder() const { return encoder_; }
  // The recurrent decoder; nullptr for the direct one.
  const LstmLayer* decoder() const { return decoder_ ? &*decoder_ : nullptr; }
  // Recurrent: hidden -> output_size, applied per step. Direct: hidden -> predicted_steps *
  // output_size, rows step-major.
  const LinearLayer& head() const { return head_; }
  const LinearLayer* summary_head() const { return summary_head_ ? &*summary_head_ : nullptr; }
  // The ReLU layer over the context; nullptr without one.
  const LinearLayer* context_encoder() const { return context_encoder_ ? &*context_encoder_ : nullptr; }
  // What the heads read: hidden_size, plus context_hidden_size with a context.
  int head_input_size() const;

 private:
  EncoderDecoderShape shape_;
  LstmLayer encoder_;
  std::optional<LstmLayer> decoder_;
  LinearLayer head_;
  std::optional<LinearLayer> summary_head_;
  std::optional<LinearLayer> context_encoder_;
  Eigen::MatrixXd context_;               // the heads' input of the last forward: the encoder's final h (and the context's rows)
  Eigen::MatrixXd side_;                  // the context of the last forward
  std::vector<Eigen::MatrixXd> decoded_;  // recurrent: decoder hidden states of the last forward
  Eigen::MatrixXd summary_;
  Eigen::Index batch_ = 0;
};

}  // namespace roadcast::nn

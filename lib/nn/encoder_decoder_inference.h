// LstmEncoderDecoder's forward pass for serving: the same arithmetic as the training network's
// forward, in Scalar precision (float in the services: twice the SIMD width of double, and
// Eigen's vectorized tanh and logistic), keeping no backward caches, and allocation-free once it
// has seen the largest batch (buffers are kept at that capacity and used by their left columns).
// A snapshot: weights are copied at construction, so later training does not reach it. Both
// decoders (recurrent, direct) and the summary head are served.
#pragma once

#include <Eigen/Core>

#include "nn/lstm_encoder_decoder.h"

namespace roadcast::nn {

template <typename Scalar>
class EncoderDecoderInference {
 public:
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  // A block of a work buffer: contiguous columns (recurrent) or a band of rows (direct).
  using Block = Eigen::Ref<Matrix, 0, Eigen::OuterStride<>>;

  explicit EncoderDecoderInference(const LstmEncoderDecoder& network);

  int input_size() const { return static_cast<int>(encoder_w_.cols()); }
  int output_size() const { return shape_.output_size; }
  int predicted_steps() const { return shape_.predicted_steps; }

  // The caller writes the observed inputs here, step-major: column t * batch + j is step t of
  // sequence j (input_size x observed_steps * batch). Valid until the next call.
  Eigen::Ref<Matrix> inputs(int observed_steps, Eigen::Index batch);
  // Runs the network on what inputs() holds.
  void run();
  // After run(): future step s's outputs (output_size x batch, column j is sequence j) and the
  // summary head's (summary_size x batch); the caller may change them in place. Valid until the
  // next call.
  Block step_outputs(int s);
  Block summary();

 private:
  // One LSTM step on the left `batch` columns: z = wx + U h, then the gates update c and h.
  void step(const Matrix& u, const Eigen::Ref<const Matrix>& wx, Eigen::Index batch);
  static void reserve(Matrix& m, Eigen::Index rows, Eigen::Index cols);

  EncoderDecoderShape shape_;
  int hidden_;
  Matrix encoder_w_, encoder_u_, decoder_w_, decoder_u_, head_a_, summary_a_;
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> encoder_b_, decoder_b_, head_b_, summary_b_;
  // Work buffers, kept at the largest size seen.
  Matrix x_, wx_, z_, h_, c_, decoded_, out_, summary_;
  int observed_steps_ = 0;
  Eigen::Index batch_ = 0;
};

extern template class EncoderDecoderInference<float>;
extern template class EncoderDecoderInference<double>;

}  // namespace roadcast::nn

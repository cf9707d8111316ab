// LstmEncoderDecoder's forward pass for serving: the same arithmetic as the training network's
// forward, in Scalar precision (float in the services: twice the SIMD width of double, and
// Eigen's vectorized tanh and logistic), keeping no backward caches, and allocation-free once it
// has seen the largest batch (buffers are kept at that capacity and used by their left columns).
// A snapshot: weights are copied at construction, so later training does not reach it. Both
// decoders (recurrent, direct) and the summary head are served.
//
// Each product runs on a stacked operand, so that it is one matrix product with nothing to copy
// or broadcast around it: an LSTM step is z = [W b U] [x_t; 1; h] (x_t written into the rows
// above the constant row, h written in place by the gates), and a head is [b A] [1; h], the
// same buffer's lower rows. The gates then run column by column, where one sequence's four
// gates, cell and state stay in the first-level cache.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "nn/lstm_encoder_decoder.h"

namespace roadcast::nn {

template <typename Scalar>
class EncoderDecoderInference {
 public:
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  // A block of a work buffer: contiguous columns (recurrent) or a band of rows (direct).
  using Block = Eigen::Ref<Matrix, 0, Eigen::OuterStride<>>;

  // direct_output_order (direct decoder only; empty: the network's order): row r of
  // direct_outputs() is the network's output direct_output_order[r], a permutation of all
  // predicted_steps * output_size of them, so that a caller gets each sequence's outputs in the
  // layout its own arithmetic runs down (stream 1: one quantity of every mode and step together).
  explicit EncoderDecoderInference(const LstmEncoderDecoder& network, const std::vector<int>& direct_output_order = {});

  int input_size() const { return input_size_; }
  int output_size() const { return shape_.output_size; }
  int predicted_steps() const { return shape_.predicted_steps; }

  // The caller writes the observed inputs here, step-major: column t * batch + j is step t of
  // sequence j (input_size x observed_steps * batch). Valid until the next call.
  Eigen::Ref<Matrix> inputs(int observed_steps, Eigen::Index batch);
  // With a context (LstmEncoderDecoder's): the caller writes each sequence's context here,
  // column j for sequence j (context_size x batch), after inputs() and before run().
  Eigen::Ref<Matrix> context();
  // Runs the network on what inputs() (and context()) hold.
  void run();
  // After run(): future step s's outputs (output_size x batch, column j is sequence j) and the
  // summary head's (summary_size x batch); the caller may change them in place. Valid until the
  // next call. step_outputs is in the network's order, so not for a reordered direct head.
  Block step_outputs(int s);
  Block summary();
  // After run(), direct decoder only: every step's outputs, one column a sequence
  // (predicted_steps * output_size x batch), rows in direct_output_order.
  Block direct_outputs();

 private:
  // One LSTM step on the left `batch` columns of `stacked` ([input; 1; h]): z = weights * stacked,
  // then the gates update c and write the new h into stacked's bottom rows.
  void step(const Matrix& weights, Matrix& stacked, Eigen::Index batch);
  static void reserve(Matrix& m, Eigen::Index rows, Eigen::Index cols);

  EncoderDecoderShape shape_;
  int input_size_, hidden_;
  // [W b U] of the encoder and the recurrent decoder; [b A] of the heads; the context's ReLU
  // layer's A and b.
  Matrix encoder_, decoder_, head_, summary_head_, context_a_;
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> context_b_;
  bool reordered_;
  // Work buffers, kept at the largest size seen: the inputs; the encoder's [x_t; 1; h]; the
  // decoder's [h_encoder; 1; h] and its states [1; h] of every step; gates, cell, new state,
  // outputs.
  // With a context, the context x the caller writes and the heads' operand [1; h; relu(C x + c)].
  Matrix x_, encoder_stacked_, decoder_stacked_, decoded_, z_, c_, h_, out_, summary_, context_in_, head_operand_;
  int observed_steps_ = 0;
  Eigen::Index batch_ = 0;
};

extern template class EncoderDecoderInference<float>;
extern template class EncoderDecoderInference<double>;

}  // namespace roadcast::nn

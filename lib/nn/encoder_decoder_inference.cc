#include "nn/encoder_decoder_inference.h"

#include <stdexcept>
#include <string>

#include "nn/flush_subnormals.h"

namespace roadcast::nn {
namespace {

// [W b U] of an LSTM layer: its product with [x; 1; h] is W x + b + U h.
Eigen::MatrixXd stacked_layer(const LstmLayer& layer) {
  Eigen::MatrixXd out(layer.w().rows(), layer.w().cols() + 1 + layer.u().cols());
  out << layer.w(), layer.b().col(0), layer.u();
  return out;
}

// [b A] of a linear layer: its product with [1; h] is A h + b.
Eigen::MatrixXd stacked_head(const LinearLayer& layer) {
  Eigen::MatrixXd out(layer.a().rows(), 1 + layer.a().cols());
  out << layer.b().col(0), layer.a();
  return out;
}

// The network's [b A] of its outputs, row r its output order[r] (order: a permutation of them, or
// empty for the network's order; only a direct head's can be reordered).
Eigen::MatrixXd stacked_head_in_order(const LstmEncoderDecoder& network, const std::vector<int>& order) {
  const Eigen::MatrixXd m = stacked_head(network.head());
  if (order.empty()) return m;
  if (network.shape().decoder != DecoderKind::kDirect)
    throw std::invalid_argument("EncoderDecoderInference: only a direct head's outputs can be reordered");
  const std::invalid_argument not_a_permutation("EncoderDecoderInference: direct_output_order is not a permutation of the head's outputs");
  if (static_cast<Eigen::Index>(order.size()) != m.rows()) throw not_a_permutation;
  std::vector<bool> seen(order.size(), false);
  Eigen::MatrixXd out(m.rows(), m.cols());
  for (std::size_t r = 0; r < order.size(); ++r) {
    const int from = order[r];
    if (from < 0 || from >= m.rows() || seen[static_cast<std::size_t>(from)]) throw not_a_permutation;
    seen[static_cast<std::size_t>(from)] = true;
    out.row(static_cast<Eigen::Index>(r)) = m.row(from);
  }
  return out;
}

}  // namespace

template <typename Scalar>
EncoderDecoderInference<Scalar>::EncoderDecoderInference(const LstmEncoderDecoder& network, const std::vector<int>& direct_output_order)
    : shape_(network.shape()),
      input_size_(static_cast<int>(network.encoder().w().cols())),
      hidden_(network.encoder().hidden_size()),
      encoder_(stacked_layer(network.encoder()).template cast<Scalar>()),
      decoder_(network.decoder() ? stacked_layer(*network.decoder()).template cast<Scalar>() : Matrix()),
      head_(stacked_head_in_order(network, direct_output_order).template cast<Scalar>()),
      summary_head_(network.summary_head() ? stacked_head(*network.summary_head()).template cast<Scalar>() : Matrix()),
      context_a_(network.context_encoder() ? network.context_encoder()->a().template cast<Scalar>() : Matrix()),
      context_b_(network.context_encoder() ? network.context_encoder()->b().col(0).template cast<Scalar>()
                                           : Eigen::Matrix<Scalar, Eigen::Dynamic, 1>()),
      reordered_(!direct_output_order.empty()) {}

template <typename Scalar>
void EncoderDecoderInference<Scalar>::reserve(Matrix& m, Eigen::Index rows, Eigen::Index cols) {
  if (m.rows() != rows || m.cols() < cols) m.resize(rows, cols);
}

template <typename Scalar>
Eigen::Ref<typename EncoderDecoderInference<Scalar>::Matrix> EncoderDecoderInference<Scalar>::inputs(int observed_steps,
                                                                                                     Eigen::Index batch) {
  if (observed_steps < 1 || batch < 1) throw std::invalid_argument("EncoderDecoderInference: empty input");
  observed_steps_ = observed_steps;
  batch_ = batch;
  reserve(x_, input_size(), observed_steps * batch);
  return x_.leftCols(observed_steps * batch);
}

template <typename Scalar>
Eigen::Ref<typename EncoderDecoderInference<Scalar>::Matrix> EncoderDecoderInference<Scalar>::context() {
  if (shape_.context_size < 1) throw std::logic_error("EncoderDecoderInference: the network reads no context");
  if (batch_ < 1) throw std::logic_error("EncoderDecoderInference: context() before inputs()");
  reserve(context_in_, shape_.context_size, batch_);
  return context_in_.leftCols(batch_);
}

template <typename Scalar>
void EncoderDecoderInference<Scalar>::step(const Matrix& weights, Matrix& stacked, Eigen::Index batch) {
  const Eigen::Index H = hidden_;
  z_.leftCols(batch).noalias() = weights * stacked.leftCols(batch);
  for (Eigen::Index j = 0; j < batch; ++j) {
    const auto z = z_.col(j).array();  // rows [i; f; g; o]
    auto c = c_.col(j).array();
    c = z.segment(H, H).logistic() * c + z.head(H).logistic() * z.segment(2 * H, H).tanh();
    // Into h_, whose columns are aligned as stacked's rows below the input are not: Eigen would
    // otherwise run the first elements of each column's tanh and logistic one at a time.
    h_.col(j).array() = z.tail(H).logistic() * c.tanh();
  }
  stacked.bottomRows(H).leftCols(batch) = h_.leftCols(batch);
}

template <typename Scalar>
void EncoderDecoderInference<Scalar>::run() {
  const Eigen::Index B = batch_, H = hidden_, I = input_size_, T = observed_steps_, S = shape_.predicted_steps;
  if (B < 1) throw std::logic_error("EncoderDecoderInference: run() before inputs()");
  const FlushSubnormals flush;  // saturated gates and decaying cells make subnormals: see its header
  reserve(encoder_stacked_, I + 1 + H, B);
  reserve(z_, 4 * H, B);
  reserve(c_, H, B);
  reserve(h_, H, B);

  // Encoder: from zero state, each step's inputs copied above the constant row.
  encoder_stacked_.row(I).setOnes();
  encoder_stacked_.bottomRows(H).setZero();
  c_.leftCols(B).setZero();
  for (Eigen::Index t = 0; t < T; ++t) {
    encoder_stacked_.topRows(I).leftCols(B) = x_.middleCols(t * B, B);
    step(encoder_, encoder_stacked_, B);
  }
  // What the heads read: [1; h], or with a context [1; h; relu(C x + c)].
  const bool with_context = shape_.context_size > 0;
  if (with_context) {
    if (context_in_.cols() < B) throw std::logic_error("EncoderDecoderInference: run() without its context");
    const Eigen::Index E = shape_.context_hidden_size;
    reserve(head_operand_, 1 + H + E, B);
    head_operand_.row(0).head(B).setOnes();
    head_operand_.middleRows(1, H).leftCols(B) = encoder_stacked_.bottomRows(H).leftCols(B);
    head_operand_.bottomRows(E).leftCols(B).noalias() = context_a_ * context_in_.leftCols(B);
    head_operand_.bottomRows(E).leftCols(B) = (head_operand_.bottomRows(E).leftCols(B).colwise() + context_b_).cwiseMax(Scalar(0));
  }
  using Operand = Eigen::Ref<const Matrix, 0, Eigen::OuterStride<>>;
  const Operand one_and_h = with_context ? Operand(head_operand_.leftCols(B)) : Operand(encoder_stacked_.bottomRows(H + 1).leftCols(B));

  if (shape_.summary_size > 0) {
    reserve(summary_, shape_.summary_size, B);
    summary_.leftCols(B).noalias() = summary_head_ * one_and_h;
  }
  if (shape_.decoder == DecoderKind::kDirect) {
    // Every step's outputs from the encoder's final h in one product.
    reserve(out_, head_.rows(), B);
    out_.leftCols(B).noalias() = head_ * one_and_h;
    return;
  }
  // Decoder: the encoder's final h is its input at every step; it starts from zero state.
  reserve(decoder_stacked_, H + 1 + H, B);
  reserve(decoded_, 1 + H, S * B);
  reserve(out_, shape_.output_size, S * B);
  decoder_stacked_.topRows(H).leftCols(B) = encoder_stacked_.bottomRows(H).leftCols(B);
  decoder_stacked_.row(H).setOnes();
  decoder_stacked_.bottomRows(H).setZero();
  c_.leftCols(B).setZero();
  decoded_.row(0).setOnes();
  for (Eigen::Index s = 0; s < S; ++s) {
    step(decoder_, decoder_stacked_, B);
    decoded_.bottomRows(H).middleCols(s * B, B) = decoder_stacked_.bottomRows(H).leftCols(B);
  }
  // The head on every step's hidden state in one product.
  out_.leftCols(S * B).noalias() = head_ * decoded_.leftCols(S * B);
}

template <typename Scalar>
typename EncoderDecoderInference<Scalar>::Block EncoderDecoderInference<Scalar>::step_outputs(int s) {
  if (s < 0 || s >= shape_.predicted_steps) throw std::out_of_range("EncoderDecoderInference: no such step");
  if (reordered_) throw std::logic_error("EncoderDecoderInference: a reordered head's outputs are direct_outputs(), not by step");
  const Eigen::Index O = shape_.output_size;
  if (shape_.decoder == DecoderKind::kDirect) return out_.block(s * O, 0, O, batch_);
  return out_.middleCols(s * batch_, batch_);
}

template <typename Scalar>
typename EncoderDecoderInference<Scalar>::Block EncoderDecoderInference<Scalar>::direct_outputs() {
  if (shape_.decoder != DecoderKind::kDirect) throw std::logic_error("EncoderDecoderInference: direct_outputs() of a recurrent decoder");
  return out_.leftCols(batch_);
}

template <typename Scalar>
typename EncoderDecoderInference<Scalar>::Block EncoderDecoderInference<Scalar>::summary() {
  if (shape_.summary_size < 1) throw std::logic_error("EncoderDecoderInference: the network has no summary head");
  return summary_.leftCols(batch_);
}

template class EncoderDecoderInference<float>;
template class EncoderDecoderInference<double>;

}  // namespace roadcast::nn

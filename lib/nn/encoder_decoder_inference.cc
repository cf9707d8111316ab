#include "nn/encoder_decoder_inference.h"

#include <stdexcept>

#include "nn/flush_subnormals.h"

namespace roadcast::nn {
namespace {

template <typename Scalar>
Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic> cast_or_empty(const Eigen::MatrixXd* m) {
  return m ? m->cast<Scalar>() : Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>();
}

}  // namespace

template <typename Scalar>
EncoderDecoderInference<Scalar>::EncoderDecoderInference(const LstmEncoderDecoder& network)
    : shape_(network.shape()),
      hidden_(network.encoder().hidden_size()),
      encoder_w_(network.encoder().w().template cast<Scalar>()),
      encoder_u_(network.encoder().u().template cast<Scalar>()),
      decoder_w_(cast_or_empty<Scalar>(network.decoder() ? &network.decoder()->w() : nullptr)),
      decoder_u_(cast_or_empty<Scalar>(network.decoder() ? &network.decoder()->u() : nullptr)),
      head_a_(network.head().a().template cast<Scalar>()),
      summary_a_(cast_or_empty<Scalar>(network.summary_head() ? &network.summary_head()->a() : nullptr)),
      encoder_b_(network.encoder().b().col(0).template cast<Scalar>()),
      decoder_b_(network.decoder() ? network.decoder()->b().col(0).template cast<Scalar>() : decltype(decoder_b_)()),
      head_b_(network.head().b().col(0).template cast<Scalar>()),
      summary_b_(network.summary_head() ? network.summary_head()->b().col(0).template cast<Scalar>() : decltype(summary_b_)()) {}

template <typename Scalar>
void EncoderDecoderInference<Scalar>::reserve(Matrix& m, Eigen::Index rows, Eigen::Index cols) {
  if (m.rows() != rows || m.cols() < cols) m.resize(rows, cols);
}

template <typename Scalar>
Eigen::Ref<typename EncoderDecoderInference<Scalar>::Matrix> EncoderDecoderInference<Scalar>::inputs(
    int observed_steps, Eigen::Index batch) {
  if (observed_steps < 1 || batch < 1) throw std::invalid_argument("EncoderDecoderInference: empty input");
  observed_steps_ = observed_steps;
  batch_ = batch;
  reserve(x_, input_size(), observed_steps * batch);
  return x_.leftCols(observed_steps * batch);
}

template <typename Scalar>
void EncoderDecoderInference<Scalar>::step(const Matrix& u, const Eigen::Ref<const Matrix>& wx, Eigen::Index batch) {
  const Eigen::Index H = hidden_;
  auto z = z_.leftCols(batch);
  auto h = h_.leftCols(batch);
  auto c = c_.leftCols(batch);
  // Into a copy of W x: Eigen's product assignment would first zero z and then add the input.
  z = wx;
  z.noalias() += u * h;
  z.topRows(2 * H) = z.topRows(2 * H).array().logistic().matrix();                // i, f
  z.middleRows(2 * H, H) = z.middleRows(2 * H, H).array().tanh().matrix();        // g
  z.bottomRows(H) = z.bottomRows(H).array().logistic().matrix();                  // o
  c.array() = z.middleRows(H, H).array() * c.array() + z.topRows(H).array() * z.middleRows(2 * H, H).array();
  h.array() = z.bottomRows(H).array() * c.array().tanh();
}

template <typename Scalar>
void EncoderDecoderInference<Scalar>::run() {
  const Eigen::Index B = batch_, H = hidden_, T = observed_steps_, S = shape_.predicted_steps;
  if (B < 1) throw std::logic_error("EncoderDecoderInference: run() before inputs()");
  const FlushSubnormals flush;  // saturated gates and decaying cells make subnormals: see its header
  reserve(wx_, 4 * H, T * B);
  reserve(z_, 4 * H, B);
  reserve(h_, H, B);
  reserve(c_, H, B);

  // Encoder: W x + b for every step in one product, then the recurrence from zero state.
  wx_.leftCols(T * B).colwise() = encoder_b_;
  wx_.leftCols(T * B).noalias() += encoder_w_ * x_.leftCols(T * B);
  h_.leftCols(B).setZero();
  c_.leftCols(B).setZero();
  const Matrix& wx_all = wx_;
  for (Eigen::Index t = 0; t < T; ++t) step(encoder_u_, wx_all.middleCols(t * B, B), B);

  if (shape_.summary_size > 0) {
    reserve(summary_, shape_.summary_size, B);
    summary_.leftCols(B).colwise() = summary_b_;
    summary_.leftCols(B).noalias() += summary_a_ * h_.leftCols(B);
  }
  if (shape_.decoder == DecoderKind::kDirect) {
    // Every step's outputs from the encoder's final h in one product.
    reserve(out_, head_a_.rows(), B);
    out_.leftCols(B).colwise() = head_b_;
    out_.leftCols(B).noalias() += head_a_ * h_.leftCols(B);
    return;
  }
  reserve(decoded_, H, S * B);
  reserve(out_, shape_.output_size, S * B);
  // Decoder: its constant input (the encoder's final h) through W once; it starts from zero state.
  wx_.leftCols(B).colwise() = decoder_b_;
  wx_.leftCols(B).noalias() += decoder_w_ * h_.leftCols(B);
  h_.leftCols(B).setZero();
  c_.leftCols(B).setZero();
  for (Eigen::Index s = 0; s < S; ++s) {
    step(decoder_u_, wx_all.leftCols(B), B);
    decoded_.middleCols(s * B, B) = h_.leftCols(B);
  }
  // The head on every step's hidden state in one product.
  out_.leftCols(S * B).colwise() = head_b_;
  out_.leftCols(S * B).noalias() += head_a_ * decoded_.leftCols(S * B);
}

template <typename Scalar>
typename EncoderDecoderInference<Scalar>::Block EncoderDecoderInference<Scalar>::step_outputs(int s) {
  if (s < 0 || s >= shape_.predicted_steps) throw std::out_of_range("EncoderDecoderInference: no such step");
  const Eigen::Index O = shape_.output_size;
  if (shape_.decoder == DecoderKind::kDirect) return out_.block(s * O, 0, O, batch_);
  return out_.middleCols(s * batch_, batch_);
}

template <typename Scalar>
typename EncoderDecoderInference<Scalar>::Block EncoderDecoderInference<Scalar>::summary() {
  if (shape_.summary_size < 1) throw std::logic_error("EncoderDecoderInference: the network has no summary head");
  return summary_.leftCols(batch_);
}

template class EncoderDecoderInference<float>;
template class EncoderDecoderInference<double>;

}  // namespace roadcast::nn

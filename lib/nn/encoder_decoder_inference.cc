#include "nn/encoder_decoder_inference.h"

#include <stdexcept>

namespace roadcast::nn {

template <typename Scalar>
EncoderDecoderInference<Scalar>::EncoderDecoderInference(const LstmEncoderDecoder& network)
    : hidden_(network.encoder().hidden_size()),
      predicted_steps_(network.predicted_steps()),
      encoder_w_(network.encoder().w().template cast<Scalar>()),
      encoder_u_(network.encoder().u().template cast<Scalar>()),
      decoder_w_(network.decoder().w().template cast<Scalar>()),
      decoder_u_(network.decoder().u().template cast<Scalar>()),
      head_a_(network.head().a().template cast<Scalar>()),
      encoder_b_(network.encoder().b().col(0).template cast<Scalar>()),
      decoder_b_(network.decoder().b().col(0).template cast<Scalar>()),
      head_b_(network.head().b().col(0).template cast<Scalar>()) {}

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
Eigen::Ref<typename EncoderDecoderInference<Scalar>::Matrix> EncoderDecoderInference<Scalar>::run() {
  const Eigen::Index B = batch_, H = hidden_, T = observed_steps_, S = predicted_steps_;
  if (B < 1) throw std::logic_error("EncoderDecoderInference: run() before inputs()");
  reserve(wx_, 4 * H, T * B);
  reserve(z_, 4 * H, B);
  reserve(h_, H, B);
  reserve(c_, H, B);
  reserve(decoded_, H, S * B);
  reserve(out_, output_size(), S * B);

  // Encoder: W x + b for every step in one product, then the recurrence from zero state.
  wx_.leftCols(T * B).colwise() = encoder_b_;
  wx_.leftCols(T * B).noalias() += encoder_w_ * x_.leftCols(T * B);
  h_.leftCols(B).setZero();
  c_.leftCols(B).setZero();
  const Matrix& wx_all = wx_;
  for (Eigen::Index t = 0; t < T; ++t) step(encoder_u_, wx_all.middleCols(t * B, B), B);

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
  return out_.leftCols(S * B);
}

template class EncoderDecoderInference<float>;
template class EncoderDecoderInference<double>;

}  // namespace roadcast::nn

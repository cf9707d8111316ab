#include "inference/stream2_model.h"

#include <stdexcept>
#include <string>

#include "nn/model_file.h"

namespace roadcast::inference {

Stream2Model::Stream2Model(int k, int observed_steps, int predicted_steps, double step_s, int hidden_size, nn::DecoderKind decoder,
                           std::uint64_t seed)
    : k_(k),
      observed_steps_(observed_steps),
      predicted_steps_(predicted_steps),
      step_s_(step_s),
      hidden_size_(hidden_size),
      rng_(seed),
      network_(std::make_unique<nn::LstmEncoderDecoder>(nn::EncoderDecoderShape{k, hidden_size, predicted_steps, k, decoder}, rng_)) {
  if (k < 1 || observed_steps < 1) throw std::invalid_argument("stream 2 needs k and observed steps of at least 1");
}

Stream2Model Stream2Model::from_file(const model::ModelFile& file) {
  const model::Architecture& a = file.architecture();
  if (a.kind() != kStream2Kind) {
    throw std::runtime_error("model '" + file.model_id() + "' is a '" + a.kind() + "', not a " + kStream2Kind);
  }
  if (a.spectrum_k() < 1 || a.input_size() != a.spectrum_k() || a.predicted_steps() < 1 || a.observed_steps() < 1) {
    throw std::runtime_error("model '" + file.model_id() + "': its architecture is incomplete");
  }
  // Files from before the choice name none: recurrent, the only decoder then.
  Stream2Model m(static_cast<int>(a.spectrum_k()), static_cast<int>(a.observed_steps()), static_cast<int>(a.predicted_steps()), a.step_s(),
                 static_cast<int>(a.hidden_size()), nn::file_decoder(file, nn::DecoderKind::kRecurrent), 0);
  nn::restore_parameters(file, m.parameters());
  return m;
}

model::ModelFile Stream2Model::to_file() {
  model::ModelFile f;
  model::Architecture& a = *f.mutable_architecture();
  a.set_kind(kStream2Kind);
  a.set_input_size(static_cast<std::uint32_t>(k_));
  a.set_spectrum_k(static_cast<std::uint32_t>(k_));
  a.set_hidden_size(static_cast<std::uint32_t>(hidden_size_));
  a.set_observed_steps(static_cast<std::uint32_t>(observed_steps_));
  a.set_predicted_steps(static_cast<std::uint32_t>(predicted_steps_));
  a.set_step_s(step_s_);
  a.set_decoder(nn::decoder_name(decoder()));
  nn::store_parameters(parameters(), f);
  return f;
}

std::vector<Eigen::MatrixXd> Stream2Model::forward(const std::vector<const Eigen::MatrixXd*>& observed) {
  const Eigen::Index b = static_cast<Eigen::Index>(observed.size());
  std::vector<Eigen::MatrixXd> inputs(static_cast<std::size_t>(observed_steps_), Eigen::MatrixXd(k_, b));
  for (Eigen::Index j = 0; j < b; ++j) {
    const Eigen::MatrixXd& o = *observed[static_cast<std::size_t>(j)];
    if (o.rows() != k_ || o.cols() != observed_steps_) throw std::invalid_argument("stream 2: an observation of another shape");
    for (int t = 0; t < observed_steps_; ++t) inputs[static_cast<std::size_t>(t)].col(j) = o.col(t);
  }
  return network_->forward(inputs);
}

void Stream2Model::backward(const std::vector<Eigen::MatrixXd>& d_output) { network_->backward(d_output); }

}  // namespace roadcast::inference

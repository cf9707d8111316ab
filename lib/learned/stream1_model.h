// Stream 1 as a whole: the observation features, their normalization, the LSTM encoder-decoder
// and the map from its raw outputs to Gaussians in metres (agent frame). It reads and writes model
// files (kind "stream1-lstm-encoder-decoder"), and refuses a file of another kind or shape.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <type_traits>
#include <vector>

#include "learned/stream1_features.h"
#include "learned/stream1_sample.h"
#include "model.pb.h"
#include "nn/lstm_encoder_decoder.h"

namespace roadcast::learned {

inline constexpr const char* kStream1Kind = "stream1-lstm-encoder-decoder";

class Stream1Model {
 public:
  // An untrained model with identity normalization; weights drawn from `seed`.
  Stream1Model(const Stream1Geometry& geometry, int hidden_size, std::uint64_t seed);
  // From a model file read by nn::read_model_file; throws std::runtime_error naming what does not fit.
  static Stream1Model from_file(const model::ModelFile& file);
  // Architecture, normalization and weights; the caller adds what it knows (id, dataset, metrics).
  model::ModelFile to_file();

  // Input mean and std per feature, and the output scale, from the training samples.
  void fit_normalization(const std::vector<Stream1Sample>& samples);
  void set_normalization_from(const Stream1Model& other);

  // Per future step, 5 x batch: mean (m, agent frame), log sigma (log m), raw rho (nn::Gaussian2
  // via gaussian_from_raw, and nn::gaussian_nll against agent-frame targets, apply directly).
  std::vector<Eigen::MatrixXd> forward(const std::vector<const Stream1Observation*>& batch);
  // d_output[s]: dLoss/d(forward()[s]). Accumulates parameter gradients.
  void backward(const std::vector<Eigen::MatrixXd>& d_output);

  std::vector<nn::Parameter*> parameters() { return network_->parameters(); }
  const Stream1Geometry& geometry() const { return geometry_; }
  int hidden_size() const { return hidden_size_; }
  const nn::LstmEncoderDecoder& network() const { return *network_; }

  // The observation's network inputs for step t, normalized, written into `into` (a column of
  // the batch, double or float) without a temporary: the serving path runs this per agent and step.
  template <typename Column>
  void normalized_input(const Stream1Observation& observation, int t, Column&& into) const {
    into = (observation.inputs.col(t) - input_mean_).cwiseQuotient(input_std_).template cast<typename std::decay_t<Column>::Scalar>();
  }
  // The network's raw outputs for future step s (5 x batch, columns in batch order) to what
  // forward() returns: means in metres from reference_m, log sigma in log metres.
  template <typename Raw>
  void raw_to_metres(Raw&& raw, const std::vector<const Stream1Observation*>& batch, int s) const {
    using Scalar = typename std::decay_t<Raw>::Scalar;
    raw.topRows(2) *= static_cast<Scalar>(output_scale_m_);
    raw.middleRows(2, 2).array() += static_cast<Scalar>(std::log(output_scale_m_));
    for (std::size_t j = 0; j < batch.size(); ++j) {
      raw.col(static_cast<Eigen::Index>(j)).head(2) += reference_m(*batch[j], geometry_, s).template cast<Scalar>();
    }
  }

 private:
  Stream1Geometry geometry_;
  int hidden_size_;
  Eigen::VectorXd input_mean_, input_std_;
  double output_scale_m_ = 1.0;
  std::mt19937_64 rng_;
  std::unique_ptr<nn::LstmEncoderDecoder> network_;
};

}  // namespace roadcast::learned

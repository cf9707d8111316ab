// Stream 1 as a whole: the observation features, their normalization, the LSTM encoder-decoder
// and the map from its raw outputs to K trajectory modes in metres (agent frame): per mode and
// future step a bivariate Gaussian, and per mode a logit of its probability (softmax over the
// modes, from the encoder's final state). It reads and writes model files (kind
// "stream1-lstm-encoder-decoder"), and refuses a file of another kind or shape.
#pragma once

#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <type_traits>
#include <vector>

#include "inference/stream1_features.h"
#include "map_based_config.pb.h"
#include "model.pb.h"
#include "nn/lstm_encoder_decoder.h"

namespace roadcast::inference {

inline constexpr const char* kStream1Kind = "stream1-lstm-encoder-decoder";
inline constexpr int kGaussianOutputs = 5;  // per mode and step: mu_x, mu_y, log sigma_x, log sigma_y, raw rho

// Input mean and std per feature, and the scale of the outputs (metres per raw unit); the lanes'
// mean and std per input (empty without lanes).
struct Stream1Normalization {
  Eigen::VectorXd input_mean, input_std;
  double output_scale_m = 1.0;
  Eigen::VectorXd lane_mean{}, lane_std{};
};

struct Stream1Network {
  int hidden_size = 48;
  int modes = 6;
  nn::DecoderKind decoder = nn::DecoderKind::kDirect;
  int lane_hidden_size = 64;  // with lanes: the ReLU layer over them (nn::EncoderDecoderShape's context)
};

class Stream1Model {
 public:
  // An untrained model with identity normalization; weights drawn from `seed`. lane_map_based:
  // the map-based method's parameters its lanes are made with (geometry.lane_paths > 0).
  Stream1Model(const Stream1Geometry& geometry, const Stream1Network& network, std::uint64_t seed,
               const config::MapBasedConfig& lane_map_based = {});
  // From a model file read by nn::read_model_file; throws std::runtime_error naming what does not fit.
  static Stream1Model from_file(const model::ModelFile& file);
  // Architecture, normalization and weights; the caller adds what it knows (id, dataset, metrics).
  model::ModelFile to_file();

  // What the inputs and outputs are scaled by (train::fit_normalization fits it to training samples).
  void set_normalization(const Stream1Normalization& normalization);
  void set_normalization_from(const Stream1Model& other);
  // Per future step, the factor on every mode's sigmas (train/sigma_calibration.h); 1 until set.
  void set_sigma_scale(const Eigen::VectorXd& scale);
  Eigen::VectorXd sigma_scale() const { return log_sigma_scale_.array().exp(); }

  // Per future step, 5 K x batch, rows 5 m .. 5 m + 4 for mode m: mean (m, agent frame), log sigma
  // (log m), raw rho (nn::Gaussian2 via gaussian_from_raw, and nn::gaussian_nll against agent-frame
  // targets, apply directly). The modes' logits are in mode_logits() until the next call.
  std::vector<Eigen::MatrixXd> forward(const std::vector<const Stream1Observation*>& batch);
  const Eigen::MatrixXd& mode_logits() const { return network_->summary(); }
  // d_output[s]: dLoss/d(forward()[s]); d_logits: dLoss/d(mode_logits()). Accumulates parameter gradients.
  void backward(const std::vector<Eigen::MatrixXd>& d_output, const Eigen::MatrixXd& d_logits);

  std::vector<nn::Parameter*> parameters() { return network_->parameters(); }
  const Stream1Geometry& geometry() const { return geometry_; }
  const Stream1Network& network_shape() const { return shape_; }
  int hidden_size() const { return shape_.hidden_size; }
  int modes() const { return shape_.modes; }
  const nn::LstmEncoderDecoder& network() const { return *network_; }
  bool reads_lanes() const { return geometry_.lane_paths > 0; }
  const config::MapBasedConfig& lane_map_based() const { return lane_map_based_; }

  // The observation's network inputs for step t, normalized, written into `into` (a column of
  // the batch, double or float) without a temporary: the serving path runs this per agent and step.
  template <typename Column>
  void normalized_input(const Stream1Observation& observation, int t, Column&& into) const {
    into = (observation.inputs.col(t) - input_mean_).cwiseQuotient(input_std_).template cast<typename std::decay_t<Column>::Scalar>();
  }
  // The observation's lanes, normalized, into `into` (lane_input_size rows).
  template <typename Column>
  void normalized_lanes(const Stream1Observation& observation, Column&& into) const {
    into = (observation.lanes - lane_mean_).cwiseQuotient(lane_std_).template cast<typename std::decay_t<Column>::Scalar>();
  }
  // What maps the network's raw outputs to forward()'s: means are raw * output_scale_m() plus
  // reference_m (or lane_reference_m for a mode on a path); log sigmas are raw plus log_sigma_offset(s) for future step s.
  double output_scale_m() const { return output_scale_m_; }
  double log_sigma_offset(int s) const { return std::log(output_scale_m_) + log_sigma_scale_(s); }

 private:
  // The network's raw outputs (per future step 5 K x batch, columns in batch order) to what
  // forward() returns.
  void raw_to_metres(std::vector<Eigen::MatrixXd>& raw, const std::vector<const Stream1Observation*>& batch) const;

  Stream1Geometry geometry_;
  Stream1Network shape_;
  config::MapBasedConfig lane_map_based_;
  Eigen::VectorXd input_mean_, input_std_, lane_mean_, lane_std_;
  double output_scale_m_ = 1.0;
  Eigen::VectorXd log_sigma_scale_;  // per future step
  std::mt19937_64 rng_;
  std::unique_ptr<nn::LstmEncoderDecoder> network_;
};

}  // namespace roadcast::inference

#include "inference/stream1_model.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "nn/model_file.h"

namespace roadcast::inference {

namespace {

constexpr int kMaxModes = 64;

}  // namespace

Stream1Model::Stream1Model(const Stream1Geometry& geometry, const Stream1Network& network, std::uint64_t seed,
                           const config::MapBasedConfig& lane_map_based)
    : geometry_(checked_geometry(geometry)),
      shape_(network),
      lane_map_based_(lane_map_based),
      input_mean_(Eigen::VectorXd::Zero(stream1_input_size(geometry))),
      input_std_(Eigen::VectorXd::Ones(stream1_input_size(geometry))),
      lane_mean_(Eigen::VectorXd::Zero(lane_input_size(geometry))),
      lane_std_(Eigen::VectorXd::Ones(lane_input_size(geometry))),
      log_sigma_scale_(Eigen::VectorXd::Zero(std::max(geometry.predicted_steps, 0))),
      rng_(seed) {
  if (!(geometry.step_s > 0)) throw std::invalid_argument("stream 1 needs a positive step");
  if (network.modes < 1 || network.modes > kMaxModes) throw std::invalid_argument("stream 1 needs 1 to 64 modes");
  if (geometry.lane_paths > 0 && network.lane_hidden_size < 1) throw std::invalid_argument("stream 1's lanes need a positive hidden size");
  network_ = std::make_unique<nn::LstmEncoderDecoder>(
      nn::EncoderDecoderShape{stream1_input_size(geometry), network.hidden_size, geometry.predicted_steps, kGaussianOutputs * network.modes,
                              network.decoder, network.modes, lane_input_size(geometry),
                              geometry.lane_paths > 0 ? network.lane_hidden_size : 0},
      rng_);
}

Stream1Model Stream1Model::from_file(const model::ModelFile& file) {
  const model::Architecture& a = file.architecture();
  if (a.kind() != kStream1Kind) {
    throw std::runtime_error("model '" + file.model_id() + "' is a '" + a.kind() + "', not a " + kStream1Kind);
  }
  // The fields the geometry check reads must first fit its ints; then it is the one check.
  constexpr std::uint32_t kIntMax = std::numeric_limits<int>::max();
  if (a.observed_steps() > kIntMax || a.steps_per_input() > kIntMax || a.neighbours() > kIntMax) {
    throw std::runtime_error("model '" + file.model_id() + "' observes " + std::to_string(a.observed_steps()) + " steps, " +
                             std::to_string(a.steps_per_input()) + " per input, with " + std::to_string(a.neighbours()) +
                             " neighbours: more than any stream 1 reads");
  }
  const Stream1Geometry g{
      static_cast<int>(a.observed_steps()), static_cast<int>(a.predicted_steps()), a.step_s(), static_cast<int>(a.heading_steps()),
      static_cast<int>(a.velocity_steps()), a.residual_over_constant_velocity(), std::max(static_cast<int>(a.steps_per_input()), 1),
      static_cast<int>(a.neighbours()), a.neighbour_radius_m(), static_cast<int>(std::min<std::uint32_t>(a.lane_paths(), kIntMax)),
      // Without lanes a file stores no points: the geometry's default, as the model had.
      a.lane_paths() > 0 ? static_cast<int>(std::min<std::uint32_t>(a.lane_points(), kIntMax)) : Stream1Geometry{}.lane_points,
      a.lane_modes()};
  try {
    checked_geometry(g);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error("model '" + file.model_id() + "': " + e.what());
  }
  // Compared wide: a file's steps_per_input could overflow an int's input size.
  const std::uint64_t made = std::uint64_t{kStream1StepFeatures} * static_cast<std::uint64_t>(g.steps_per_input) +
                             std::uint64_t{kStream1NeighbourFeatures} * static_cast<std::uint64_t>(g.neighbours);
  if (std::uint64_t{a.input_size()} != made) {
    throw std::runtime_error("model '" + file.model_id() + "' takes " + std::to_string(a.input_size()) +
                             " inputs per encoder step; stream 1 makes " + std::to_string(made) + " (" +
                             std::to_string(kStream1StepFeatures) + " per step of " + std::to_string(g.steps_per_input) + " steps, " +
                             std::to_string(kStream1NeighbourFeatures) + " per neighbour of " + std::to_string(g.neighbours) + ")");
  }
  const int input_size = stream1_input_size(g);
  const model::Normalization& n = file.normalization();
  if (n.input_mean_size() != input_size || n.input_std_size() != input_size || !(n.output_scale_m() > 0)) {
    throw std::runtime_error("model '" + file.model_id() + "': its normalization is incomplete");
  }
  if (g.predicted_steps < 1) throw std::runtime_error("model '" + file.model_id() + "' predicts no steps");
  if (a.modes() < 1 || a.modes() > kMaxModes) {
    throw std::runtime_error("model '" + file.model_id() + "' names " + std::to_string(a.modes()) +
                             " trajectory modes (1 to 64; a file of 0 predates multimodal stream 1: retrain it)");
  }
  const Stream1Network network{static_cast<int>(a.hidden_size()), static_cast<int>(a.modes()), nn::file_decoder(file, std::nullopt),
                               static_cast<int>(std::min<std::uint32_t>(a.lane_hidden_size(), kIntMax))};
  const int lane_size = lane_input_size(g);
  if (g.lane_paths > 0 && (network.lane_hidden_size < 1 || network.decoder != nn::DecoderKind::kDirect)) {
    throw std::runtime_error("model '" + file.model_id() + "' reads lanes without a direct head of a lane layer");
  }
  if (n.lane_mean_size() != lane_size || n.lane_std_size() != lane_size) {
    throw std::runtime_error("model '" + file.model_id() + "': its lanes' normalization is not one per lane input");
  }
  // The architecture is read before any weight: it must not ask for more than the file holds.
  std::size_t values = 0;
  for (const model::Tensor& t : file.weights()) values += static_cast<std::size_t>(t.values_size());
  const double direct_head = static_cast<double>(a.hidden_size()) * a.predicted_steps() * kGaussianOutputs * a.modes();
  if (static_cast<double>(a.hidden_size()) * a.hidden_size() > static_cast<double>(values) ||
      (network.decoder == nn::DecoderKind::kDirect && direct_head > static_cast<double>(values))) {
    throw std::runtime_error("model '" + file.model_id() + "': its architecture needs more weights than the file holds");
  }
  Stream1Model m(g, network, 0, a.lane_map_based());
  for (int i = 0; i < input_size; ++i) {
    m.input_mean_(i) = n.input_mean(i);
    m.input_std_(i) = n.input_std(i);
    if (!(m.input_std_(i) > 0)) throw std::runtime_error("model '" + file.model_id() + "': input std not positive");
  }
  for (int i = 0; i < lane_size; ++i) {
    m.lane_mean_(i) = n.lane_mean(i);
    m.lane_std_(i) = n.lane_std(i);
    if (!(m.lane_std_(i) > 0)) throw std::runtime_error("model '" + file.model_id() + "': lane std not positive");
  }
  m.output_scale_m_ = n.output_scale_m();
  if (n.sigma_scale_size() > 0) {
    if (n.sigma_scale_size() != g.predicted_steps) {
      throw std::runtime_error("model '" + file.model_id() + "': its sigma scale is not one per predicted step");
    }
    Eigen::VectorXd scale(g.predicted_steps);
    for (int s = 0; s < g.predicted_steps; ++s) scale(s) = n.sigma_scale(s);
    if (!(scale.array() > 0).all() || !scale.allFinite()) {
      throw std::runtime_error("model '" + file.model_id() + "': its sigma scale is not finite and positive");
    }
    m.set_sigma_scale(scale);
  }
  nn::restore_parameters(file, m.parameters());
  return m;
}

model::ModelFile Stream1Model::to_file() {
  model::ModelFile f;
  model::Architecture& a = *f.mutable_architecture();
  a.set_kind(kStream1Kind);
  a.set_input_size(static_cast<std::uint32_t>(stream1_input_size(geometry_)));
  a.set_steps_per_input(static_cast<std::uint32_t>(geometry_.steps_per_input));
  a.set_neighbours(static_cast<std::uint32_t>(geometry_.neighbours));
  a.set_neighbour_radius_m(geometry_.neighbour_radius_m);
  a.set_hidden_size(static_cast<std::uint32_t>(shape_.hidden_size));
  a.set_modes(static_cast<std::uint32_t>(shape_.modes));
  a.set_decoder(nn::decoder_name(shape_.decoder));
  a.set_observed_steps(static_cast<std::uint32_t>(geometry_.observed_steps));
  a.set_predicted_steps(static_cast<std::uint32_t>(geometry_.predicted_steps));
  a.set_step_s(geometry_.step_s);
  a.set_residual_over_constant_velocity(geometry_.residual);
  a.set_velocity_steps(static_cast<std::uint32_t>(geometry_.velocity_steps));
  a.set_heading_steps(static_cast<std::uint32_t>(geometry_.heading_steps));
  if (reads_lanes()) {
    a.set_lane_paths(static_cast<std::uint32_t>(geometry_.lane_paths));
    a.set_lane_points(static_cast<std::uint32_t>(geometry_.lane_points));
    a.set_lane_hidden_size(static_cast<std::uint32_t>(shape_.lane_hidden_size));
    a.set_lane_modes(geometry_.lane_modes);
    *a.mutable_lane_map_based() = lane_map_based_;
  }
  model::Normalization& n = *f.mutable_normalization();
  for (Eigen::Index i = 0; i < input_mean_.size(); ++i) {
    n.add_input_mean(input_mean_(i));
    n.add_input_std(input_std_(i));
  }
  for (Eigen::Index i = 0; i < lane_mean_.size(); ++i) {
    n.add_lane_mean(lane_mean_(i));
    n.add_lane_std(lane_std_(i));
  }
  n.set_output_scale_m(output_scale_m_);
  if (!log_sigma_scale_.isZero(0.0)) {
    for (Eigen::Index s = 0; s < log_sigma_scale_.size(); ++s) n.add_sigma_scale(std::exp(log_sigma_scale_(s)));
  }
  nn::store_parameters(parameters(), f);
  return f;
}

void Stream1Model::set_normalization(const Stream1Normalization& normalization) {
  if (normalization.input_mean.size() != input_mean_.size() || normalization.input_std.size() != input_std_.size()) {
    throw std::invalid_argument("set_normalization: " + std::to_string(normalization.input_mean.size()) + " features, the model has " +
                                std::to_string(input_mean_.size()));
  }
  if (normalization.lane_mean.size() != lane_mean_.size() || normalization.lane_std.size() != lane_std_.size()) {
    throw std::invalid_argument("set_normalization: " + std::to_string(normalization.lane_mean.size()) + " lane inputs, the model has " +
                                std::to_string(lane_mean_.size()));
  }
  input_mean_ = normalization.input_mean;
  input_std_ = normalization.input_std;
  output_scale_m_ = normalization.output_scale_m;
  lane_mean_ = normalization.lane_mean;
  lane_std_ = normalization.lane_std;
}

void Stream1Model::set_normalization_from(const Stream1Model& other) {
  input_mean_ = other.input_mean_;
  input_std_ = other.input_std_;
  output_scale_m_ = other.output_scale_m_;
  log_sigma_scale_ = other.log_sigma_scale_;
  lane_mean_ = other.lane_mean_;
  lane_std_ = other.lane_std_;
}

void Stream1Model::set_sigma_scale(const Eigen::VectorXd& scale) {
  if (scale.size() != geometry_.predicted_steps || !(scale.array() > 0).all()) {
    throw std::invalid_argument("stream 1: a sigma scale is one positive factor per predicted step");
  }
  log_sigma_scale_ = scale.array().log();
}

void Stream1Model::raw_to_metres(std::vector<Eigen::MatrixXd>& raw, const std::vector<const Stream1Observation*>& batch) const {
  Eigen::Matrix2Xd path_m;
  for (std::size_t j = 0; j < batch.size(); ++j) {
    const Eigen::Index col = static_cast<Eigen::Index>(j);
    for (int m = 0; m < shape_.modes; ++m) {
      const bool on_path = lane_reference_m(*batch[j], geometry_, m, path_m);
      for (int s = 0; s < geometry_.predicted_steps; ++s) {
        auto out = raw[static_cast<std::size_t>(s)].col(col).segment<kGaussianOutputs>(kGaussianOutputs * m);
        out.head<2>() = out.head<2>() * output_scale_m_ + (on_path ? Eigen::Vector2d(path_m.col(s)) : reference_m(*batch[j], geometry_, s));
        out.segment<2>(2).array() += log_sigma_offset(s);
      }
    }
  }
}

std::vector<Eigen::MatrixXd> Stream1Model::forward(const std::vector<const Stream1Observation*>& batch) {
  const Eigen::Index b = static_cast<Eigen::Index>(batch.size());
  const int steps_in = encoder_steps(geometry_);
  std::vector<Eigen::MatrixXd> inputs(static_cast<std::size_t>(steps_in), Eigen::MatrixXd(input_mean_.size(), b));
  for (Eigen::Index j = 0; j < b; ++j) {
    for (int t = 0; t < steps_in; ++t) normalized_input(*batch[static_cast<std::size_t>(j)], t, inputs[static_cast<std::size_t>(t)].col(j));
  }
  Eigen::MatrixXd lanes(lane_mean_.size(), reads_lanes() ? b : 0);
  if (reads_lanes()) {
    for (Eigen::Index j = 0; j < b; ++j) normalized_lanes(*batch[static_cast<std::size_t>(j)], lanes.col(j));
  }
  std::vector<Eigen::MatrixXd> out = network_->forward(inputs, lanes);
  raw_to_metres(out, batch);
  return out;
}

void Stream1Model::backward(const std::vector<Eigen::MatrixXd>& d_output, const Eigen::MatrixXd& d_logits) {
  std::vector<Eigen::MatrixXd> d_raw = d_output;
  for (Eigen::MatrixXd& d : d_raw) {
    for (int m = 0; m < shape_.modes; ++m) d.middleRows(kGaussianOutputs * m, 2) *= output_scale_m_;
  }
  network_->backward(d_raw, d_logits);
}

}  // namespace roadcast::inference

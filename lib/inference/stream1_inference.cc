#include "inference/stream1_inference.h"

#include <utility>

#include "nn/gaussian_head.h"

namespace roadcast::inference {
namespace {

// Row q * K * S + m * S + s of the reordered head is the network's output s * 5 K + 5 m + q:
// quantity q of mode m at future step s.
std::vector<int> by_quantity_mode_step(const Stream1Model& model) {
  const int K = model.modes(), S = model.geometry().predicted_steps;
  std::vector<int> order;
  order.reserve(static_cast<std::size_t>(kGaussianOutputs * K * S));
  for (int q = 0; q < kGaussianOutputs; ++q) {
    for (int m = 0; m < K; ++m) {
      for (int s = 0; s < S; ++s) order.push_back(s * kGaussianOutputs * K + kGaussianOutputs * m + q);
    }
  }
  return order;
}

bool is_direct(const Stream1Model& model) { return model.network().shape().decoder == nn::DecoderKind::kDirect; }

}  // namespace

Stream1Inference::Stream1Inference(const Stream1Model& model) : Stream1Inference(model, by_quantity_mode_step(model)) {}

Stream1Inference::Stream1Inference(const Stream1Model& model, std::vector<int> layout)
    : model_(model),
      network_(model.network(), is_direct(model) ? layout : std::vector<int>{}),
      order_(is_direct(model) ? std::vector<int>{} : std::move(layout)) {
  const Stream1Geometry& g = model.geometry();
  const int K = model.modes(), S = g.predicted_steps;
  reference_time_s_.resize(K * S);
  log_sigma_offset_.resize(K * S);
  for (int m = 0; m < K; ++m) {
    for (int s = 0; s < S; ++s) {
      reference_time_s_(m * S + s) = static_cast<float>(reference_time_s(g, s));
      log_sigma_offset_(m * S + s) = static_cast<float>(model.log_sigma_offset(s));
    }
  }
}

void Stream1Inference::run(const std::vector<const Stream1Observation*>& batch) {
  const Eigen::Index b = static_cast<Eigen::Index>(batch.size());
  const int steps_in = encoder_steps(model_.geometry());
  Eigen::Ref<Eigen::MatrixXf> x = network_.inputs(steps_in, b);
  for (Eigen::Index j = 0; j < b; ++j) {
    for (int t = 0; t < steps_in; ++t) model_.normalized_input(*batch[static_cast<std::size_t>(j)], t, x.col(t * b + j));
  }
  if (model_.reads_lanes()) {
    Eigen::Ref<Eigen::MatrixXf> lanes = network_.context();
    for (Eigen::Index j = 0; j < b; ++j) model_.normalized_lanes(*batch[static_cast<std::size_t>(j)], lanes.col(j));
  }
  network_.run();
  if (!order_.empty()) {
    // The recurrent decoder gives its outputs step by step: gathered into the same layout.
    const Eigen::Index O = kGaussianOutputs * model_.modes();
    recurrent_outputs_.resize(static_cast<Eigen::Index>(order_.size()), b);
    for (std::size_t r = 0; r < order_.size(); ++r) {
      recurrent_outputs_.row(static_cast<Eigen::Index>(r)) = network_.step_outputs(order_[r] / static_cast<int>(O)).row(order_[r] % O);
    }
  }
  const auto scale = static_cast<float>(model_.output_scale_m());
  const auto rho_limit = static_cast<float>(nn::kRhoLimit);
  const auto log_sigma_limit = static_cast<float>(nn::kLogSigmaLimit);
  for (Eigen::Index j = 0; j < b; ++j) {
    Gaussians g = gaussians(j);
    const Eigen::Vector2f velocity = batch[static_cast<std::size_t>(j)]->velocity_mps.cast<float>();
    g.col(0) = g.col(0) * scale + velocity.x() * reference_time_s_;
    g.col(1) = g.col(1) * scale + velocity.y() * reference_time_s_;
    // A mode on a lane's path is measured from the path instead.
    for (int m = 0; m < model_.modes(); ++m) {
      if (!lane_reference_m(*batch[static_cast<std::size_t>(j)], model_.geometry(), m, path_m_)) continue;
      const Eigen::Index S = model_.geometry().predicted_steps;
      g.col(0).segment(m * S, S) += path_m_.row(0).transpose().cast<float>().array() - velocity.x() * reference_time_s_.segment(m * S, S);
      g.col(1).segment(m * S, S) += path_m_.row(1).transpose().cast<float>().array() - velocity.y() * reference_time_s_.segment(m * S, S);
    }
    g.col(2) = (g.col(2) + log_sigma_offset_).max(-log_sigma_limit).min(log_sigma_limit).exp();
    g.col(3) = (g.col(3) + log_sigma_offset_).max(-log_sigma_limit).min(log_sigma_limit).exp();
    g.col(4) = g.col(4).tanh().max(-rho_limit).min(rho_limit);
  }
}

Stream1Inference::Gaussians Stream1Inference::gaussians(Eigen::Index j) {
  float* column = order_.empty() ? network_.direct_outputs().col(j).data() : recurrent_outputs_.col(j).data();
  return Gaussians(column, reference_time_s_.size(), kGaussianOutputs);
}

}  // namespace roadcast::inference

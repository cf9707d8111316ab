#include "train/stream1_task.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "nn/gaussian_head.h"
#include "nn/model_file.h"
#include "nn/softmax.h"
#include "train/sigma_calibration.h"

namespace roadcast::train {

Stream1Task::Stream1Task(inference::Stream1Model model, std::vector<Stream1Sample> train, std::vector<Stream1Sample> validation,
                         config::SpectralRegularizationConfig regularization, ModeTraining training)
    : model_(std::move(model)),
      train_(std::move(train)),
      validation_(std::move(validation)),
      regularization_(std::move(regularization)),
      training_(training) {}

double Stream1Task::train_loss(const std::vector<std::size_t>& batch, bool warm_up, bool backward) {
  std::vector<const Stream1Sample*> samples;
  samples.reserve(batch.size());
  for (std::size_t k : batch) samples.push_back(&train_[k]);
  return loss(samples, warm_up, regularization_.enabled(), backward);
}

void Stream1Task::restore(const model::ModelFile& file) {
  const inference::Stream1Model restored = inference::Stream1Model::from_file(file);
  const inference::Stream1Geometry& a = restored.geometry();
  const inference::Stream1Geometry& b = model_.geometry();
  if (restored.hidden_size() != model_.hidden_size() || restored.modes() != model_.modes() ||
      restored.network_shape().decoder != model_.network_shape().decoder || a.predicted_steps != b.predicted_steps ||
      a.observed_steps != b.observed_steps || a.lane_paths != b.lane_paths || a.lane_points != b.lane_points) {
    throw std::runtime_error("resume: the checkpoint is of another architecture than this training config");
  }
  // Into the parameters in place: the optimizer holds their addresses.
  nn::restore_parameters(file, model_.parameters());
  model_.set_normalization_from(restored);
}

std::vector<int> Stream1Task::winners(const std::vector<const Stream1Sample*>& batch, const std::vector<Eigen::MatrixXd>& out) const {
  std::vector<int> winner(batch.size(), 0);
  for (std::size_t j = 0; j < batch.size(); ++j) {
    const Eigen::Index col = static_cast<Eigen::Index>(j);
    double best = std::numeric_limits<double>::infinity();
    for (int m = 0; m < model_.modes(); ++m) {
      double displacement = 0;
      for (std::size_t s = 0; s < out.size(); ++s) {
        displacement +=
            (out[s].col(col).segment<2>(inference::kGaussianOutputs * m) - batch[j]->target_m.col(static_cast<Eigen::Index>(s))).norm();
      }
      // The anchor keeps a sample unless another mode is closer by the margin.
      if (m == 0 && training_.anchored) displacement *= 1.0 - training_.anchor_margin;
      if (displacement < best) {
        best = displacement;
        winner[j] = m;
      }
    }
  }
  return winner;
}

double Stream1Task::assigned_loss(const std::vector<const Stream1Sample*>& batch, const std::vector<Eigen::Index>& columns,
                                  const std::vector<int>& modes, const std::vector<Eigen::MatrixXd>& out, bool warm_up, bool regularize,
                                  std::vector<Eigen::MatrixXd>& d_out) {
  if (columns.empty()) return 0.0;
  const int steps = model_.geometry().predicted_steps;
  const Eigen::Index n = static_cast<Eigen::Index>(columns.size());
  // nn's losses are means over what they are given: as a share of the whole batch here.
  const double weight = static_cast<double>(n) / static_cast<double>(batch.size()) / steps;
  std::vector<const Stream1Sample*> samples;
  for (Eigen::Index c : columns) samples.push_back(batch[static_cast<std::size_t>(c)]);
  double total = 0;
  Eigen::MatrixXd target(2, n), raw(inference::kGaussianOutputs, n), d;
  for (int s = 0; s < steps; ++s) {
    const Eigen::MatrixXd& o = out[static_cast<std::size_t>(s)];
    for (Eigen::Index i = 0; i < n; ++i) {
      target.col(i) = samples[static_cast<std::size_t>(i)]->target_m.col(s);
      raw.col(i) = o.col(columns[static_cast<std::size_t>(i)])
                       .segment<inference::kGaussianOutputs>(inference::kGaussianOutputs * modes[static_cast<std::size_t>(i)]);
    }
    if (warm_up) {
      Eigen::MatrixXd d_mean;
      total += weight * nn::mse(raw.topRows(2), target, d_mean);
      d = Eigen::MatrixXd::Zero(inference::kGaussianOutputs, n);
      d.topRows(2) = d_mean;
    } else {
      total += weight * nn::gaussian_nll(raw, target, d);
      if (regularize) total += weight * cluster_term(samples, s, raw, d);
    }
    Eigen::MatrixXd& d_step = d_out[static_cast<std::size_t>(s)];
    for (Eigen::Index i = 0; i < n; ++i) {
      d_step.col(columns[static_cast<std::size_t>(i)])
          .segment<inference::kGaussianOutputs>(inference::kGaussianOutputs * modes[static_cast<std::size_t>(i)]) += weight * d.col(i);
    }
  }
  return total;
}

std::vector<std::string> Stream1Task::calibrate(model::ModelFile& best) {
  if (!training_.calibrate_sigma || validation_.empty()) return {};
  inference::Stream1Model m = inference::Stream1Model::from_file(best);
  MahalanobisPool pool(m.geometry().predicted_steps);
  pool.add(m, validation_);
  const Eigen::VectorXd scale = apply_sigma_correction(best, pool.correction());
  return {fmt::format("sigma calibrated on {} validation windows: x{:.2f} at the first step, x{:.2f} at the last", validation_.size(),
                      scale(0), scale(scale.size() - 1))};
}

std::vector<Eigen::MatrixXd> Stream1Task::forward(const std::vector<const Stream1Sample*>& batch) {
  std::vector<const inference::Stream1Observation*> observations;
  observations.reserve(batch.size());
  for (const Stream1Sample* s : batch) observations.push_back(&s->observation);
  return model_.forward(observations);
}

double Stream1Task::loss(const std::vector<const Stream1Sample*>& batch, bool warm_up, bool regularize, bool backward) {
  return loss_of(batch, forward(batch), warm_up, regularize, backward);
}

double Stream1Task::loss_of(const std::vector<const Stream1Sample*>& batch, const std::vector<Eigen::MatrixXd>& out, bool warm_up,
                            bool regularize, bool backward) {
  const Eigen::Index B = static_cast<Eigen::Index>(batch.size());
  const std::vector<int> winner = winners(batch, out);
  std::vector<Eigen::MatrixXd> d_out(out.size(), Eigen::MatrixXd::Zero(inference::kGaussianOutputs * model_.modes(), B));
  std::vector<Eigen::Index> all(static_cast<std::size_t>(B)), won_elsewhere;
  std::vector<int> anchor(static_cast<std::size_t>(B), 0), elsewhere;
  for (Eigen::Index j = 0; j < B; ++j) {
    all[static_cast<std::size_t>(j)] = j;
    if (winner[static_cast<std::size_t>(j)] != 0) {
      won_elsewhere.push_back(j);
      elsewhere.push_back(winner[static_cast<std::size_t>(j)]);
    }
  }
  double total = 0;
  if (training_.anchored) {
    total += assigned_loss(batch, all, anchor, out, warm_up, regularize, d_out);
    total += assigned_loss(batch, won_elsewhere, elsewhere, out, warm_up, regularize, d_out);
  } else {
    total += assigned_loss(batch, all, winner, out, warm_up, regularize, d_out);
  }
  Eigen::MatrixXd d_logits;
  total += training_.mode_loss_weight * nn::cross_entropy(model_.mode_logits(), winner, d_logits);
  d_logits *= training_.mode_loss_weight;
  if (backward) model_.backward(d_out, d_logits);
  return total;
}

double Stream1Task::cluster_term(const std::vector<const Stream1Sample*>& batch, int step, const Eigen::MatrixXd& out,
                                 Eigen::MatrixXd& d) const {
  const double per_sample = 1.0 / static_cast<double>(batch.size());
  double term = 0;
  for (std::size_t j = 0; j < batch.size(); ++j) {
    const Stream1Sample& s = *batch[j];
    if (s.cluster_valid.empty() || !s.cluster_valid[static_cast<std::size_t>(step)]) continue;
    const Eigen::Index col = static_cast<Eigen::Index>(j);
    const Eigen::Vector2d dmu = out.col(col).head<2>() - s.cluster_centre_m.col(step);
    const Eigen::Vector2d sigma = out.col(col).segment<2>(2).array().exp();
    const Eigen::Vector2d dsigma = sigma - s.cluster_spread_m.col(step);
    term += per_sample * (regularization_.b1() * dmu.norm() + regularization_.b2() * dsigma.norm());
    // d|v|/dv = v/|v| (zero at zero); sigma = exp(raw), so d/draw picks up a factor sigma.
    if (dmu.norm() > 0) d.col(col).head<2>() += per_sample * regularization_.b1() * dmu / dmu.norm();
    if (dsigma.norm() > 0) {
      d.col(col).segment<2>(2) += per_sample * regularization_.b2() * (dsigma / dsigma.norm()).cwiseProduct(sigma);
    }
  }
  return term;
}

ValidationScore Stream1Task::validate() {
  ValidationScore score;
  if (validation_.empty()) return score;
  const int steps = model_.geometry().predicted_steps;
  double loss_sum = 0, ade = 0, fde = 0, min_fde = 0;
  for_each_batch(validation_, [&](const std::vector<const Stream1Sample*>& batch) {
    // One forward pass for the loss and the errors.
    const std::vector<Eigen::MatrixXd> out = forward(batch);
    loss_sum += loss_of(batch, out, false, false, false) * static_cast<double>(batch.size());
    for (std::size_t j = 0; j < batch.size(); ++j) {
      const Eigen::Index col = static_cast<Eigen::Index>(j);
      const Eigen::Matrix2Xd& truth = batch[j]->target_m;
      const auto error_m = [&](int mode, int step) {
        return (out[static_cast<std::size_t>(step)].col(col).segment<2>(inference::kGaussianOutputs * mode) - truth.col(step)).norm();
      };
      Eigen::Index best = 0;
      model_.mode_logits().col(col).maxCoeff(&best);
      for (int s = 0; s < steps; ++s) ade += error_m(static_cast<int>(best), s) / steps;
      fde += error_m(static_cast<int>(best), steps - 1);
      double least = std::numeric_limits<double>::infinity();
      for (int m = 0; m < model_.modes(); ++m) least = std::min(least, error_m(m, steps - 1));
      min_fde += least;
    }
  });
  const double n = static_cast<double>(validation_.size());
  score.loss = loss_sum / n;
  score.errors = {{"ade_m", ade / n}, {"fde_m", fde / n}, {"min_fde_m", min_fde / n}};
  return score;
}

}  // namespace roadcast::train

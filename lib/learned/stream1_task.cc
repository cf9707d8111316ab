#include "learned/stream1_task.h"

#include <stdexcept>

#include "nn/gaussian_head.h"
#include "nn/model_file.h"

namespace roadcast::learned {

Stream1Task::Stream1Task(Stream1Model model, std::vector<Stream1Sample> train, std::vector<Stream1Sample> validation,
                         config::SpectralRegularizationConfig regularization)
    : model_(std::move(model)), train_(std::move(train)), validation_(std::move(validation)), regularization_(std::move(regularization)) {}

double Stream1Task::train_loss(const std::vector<std::size_t>& batch, bool warm_up, bool backward) {
  std::vector<const Stream1Sample*> samples;
  samples.reserve(batch.size());
  for (std::size_t k : batch) samples.push_back(&train_[k]);
  return loss(samples, warm_up, regularization_.enabled(), backward);
}

void Stream1Task::restore(const model::ModelFile& file) {
  const Stream1Model restored = Stream1Model::from_file(file);
  const Stream1Geometry& a = restored.geometry();
  const Stream1Geometry& b = model_.geometry();
  if (restored.hidden_size() != model_.hidden_size() || a.predicted_steps != b.predicted_steps || a.observed_steps != b.observed_steps) {
    throw std::runtime_error("resume: the checkpoint is of another architecture than this training config");
  }
  // Into the parameters in place: the optimizer holds their addresses.
  nn::restore_parameters(file, model_.parameters());
  model_.set_normalization_from(restored);
}

double Stream1Task::loss(const std::vector<const Stream1Sample*>& batch, bool warm_up, bool regularize, bool backward) {
  std::vector<const Stream1Observation*> observations;
  observations.reserve(batch.size());
  for (const Stream1Sample* s : batch) observations.push_back(&s->observation);
  const std::vector<Eigen::MatrixXd> out = model_.forward(observations);
  const int steps = model_.geometry().predicted_steps;
  const double per_step = 1.0 / steps;
  std::vector<Eigen::MatrixXd> d_out(out.size());
  double total = 0;
  Eigen::MatrixXd target(2, static_cast<Eigen::Index>(batch.size()));
  for (int s = 0; s < steps; ++s) {
    for (std::size_t j = 0; j < batch.size(); ++j) target.col(static_cast<Eigen::Index>(j)) = batch[j]->target_m.col(s);
    Eigen::MatrixXd& d = d_out[static_cast<std::size_t>(s)];
    const Eigen::MatrixXd& o = out[static_cast<std::size_t>(s)];
    if (warm_up) {
      Eigen::MatrixXd d_mean;
      total += per_step * nn::mse(o.topRows(2), target, d_mean);
      d = Eigen::MatrixXd::Zero(5, target.cols());
      d.topRows(2) = d_mean;
    } else {
      total += per_step * nn::gaussian_nll(o, target, d);
      if (regularize) total += per_step * cluster_term(batch, s, o, d);
    }
    d *= per_step;
  }
  if (backward) model_.backward(d_out);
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

double Stream1Task::mean_nll(const std::vector<Stream1Sample>& samples) {
  return batched_mean(samples, [this](const std::vector<const Stream1Sample*>& b) { return loss(b, false, false, false); });
}

}  // namespace roadcast::learned

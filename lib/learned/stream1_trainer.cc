#include "learned/stream1_trainer.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include "nn/gaussian_head.h"
#include "nn/model_file.h"
#include "nn/optimizer.h"

namespace roadcast::learned {
namespace {

constexpr std::size_t kEvalBatch = 512;

std::unique_ptr<nn::Optimizer> make_optimizer(const config::Stream1TrainConfig& c, std::vector<nn::Parameter*> params) {
  if (c.optimizer() == config::Stream1TrainConfig::RMSPROP) return std::make_unique<nn::RmsProp>(std::move(params), c.learning_rate());
  return std::make_unique<nn::Adam>(std::move(params), c.learning_rate());
}

}  // namespace

Stream1Trainer::Stream1Trainer(const config::Stream1TrainConfig& config, Stream1Model model,
                               std::vector<Stream1Sample> train, std::vector<Stream1Sample> validation)
    : config_(config),
      model_(std::move(model)),
      train_(std::move(train)),
      validation_(std::move(validation)),
      optimizer_(make_optimizer(config, model_.parameters())),
      best_validation_nll_(std::numeric_limits<double>::infinity()) {
  if (train_.empty()) throw std::invalid_argument("stream 1 training: no training samples");
  if (config_.batch_size() < 1 || config_.steps() < 1) throw std::invalid_argument("stream 1 training: batch_size and steps must be positive");
  best_ = model_.to_file();
}

double Stream1Trainer::batch_loss(const std::vector<const Stream1Sample*>& batch, bool nll, bool backward) {
  std::vector<const Stream1Observation*> observations;
  observations.reserve(batch.size());
  for (const Stream1Sample* s : batch) observations.push_back(&s->observation);
  const std::vector<Eigen::MatrixXd> out = model_.forward(observations);
  const int steps = model_.geometry().predicted_steps;
  const double per_step = 1.0 / steps;
  std::vector<Eigen::MatrixXd> d_out(out.size());
  double loss = 0;
  Eigen::MatrixXd target(2, static_cast<Eigen::Index>(batch.size()));
  for (int s = 0; s < steps; ++s) {
    for (std::size_t j = 0; j < batch.size(); ++j) target.col(static_cast<Eigen::Index>(j)) = batch[j]->target_m.col(s);
    Eigen::MatrixXd& d = d_out[static_cast<std::size_t>(s)];
    if (nll) {
      loss += per_step * nn::gaussian_nll(out[static_cast<std::size_t>(s)], target, d);
    } else {
      Eigen::MatrixXd d_mean;
      loss += per_step * nn::mse(out[static_cast<std::size_t>(s)].topRows(2), target, d_mean);
      d = Eigen::MatrixXd::Zero(5, target.cols());
      d.topRows(2) = d_mean;
    }
    d *= per_step;
  }
  if (backward) model_.backward(d_out);
  return loss;
}

double Stream1Trainer::mean_nll(const std::vector<Stream1Sample>& samples) {
  if (samples.empty()) return std::numeric_limits<double>::quiet_NaN();
  double total = 0;
  for (std::size_t start = 0; start < samples.size(); start += kEvalBatch) {
    std::vector<const Stream1Sample*> batch;
    for (std::size_t k = start; k < std::min(samples.size(), start + kEvalBatch); ++k) batch.push_back(&samples[k]);
    total += batch_loss(batch, true, false) * static_cast<double>(batch.size());
  }
  return total / static_cast<double>(samples.size());
}

model::ModelFile Stream1Trainer::checkpoint_file(int step) {
  model::ModelFile f = model_.to_file();
  model::TrainingState& state = *f.mutable_training_state();
  state.set_step(static_cast<std::uint64_t>(step));
  optimizer_->save_state(state);
  state.set_best_validation_nll(best_validation_nll_);
  *state.mutable_best_weights() = best_.weights();
  return f;
}

void Stream1Trainer::resume(const model::ModelFile& checkpoint) {
  if (!checkpoint.has_training_state()) throw std::runtime_error("resume: the file is a model, not a checkpoint");
  Stream1Model restored = Stream1Model::from_file(checkpoint);
  if (restored.hidden_size() != model_.hidden_size() || restored.geometry().predicted_steps != model_.geometry().predicted_steps ||
      restored.geometry().observed_steps != model_.geometry().observed_steps) {
    throw std::runtime_error("resume: the checkpoint is of another architecture than this training config");
  }
  model_ = std::move(restored);
  optimizer_ = make_optimizer(config_, model_.parameters());
  optimizer_->load_state(checkpoint.training_state());
  step_ = static_cast<int>(checkpoint.training_state().step());
  best_validation_nll_ = checkpoint.training_state().best_validation_nll();
  best_ = model_.to_file();
  *best_.mutable_weights() = checkpoint.training_state().best_weights();
}

TrainingResult Stream1Trainer::train(const ProgressCallback& progress, const CheckpointCallback& checkpoint, int report_every) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  const auto elapsed_s = [&] { return std::chrono::duration<double>(clock::now() - start).count(); };
  const int steps = config_.steps();
  const int first_step = step_;
  const std::size_t batch_size = std::min<std::size_t>(static_cast<std::size_t>(config_.batch_size()), train_.size());
  TrainingResult result;
  TrainingProgress p;
  p.steps = steps;
  p.validation_nll = std::numeric_limits<double>::quiet_NaN();
  double loss_sum = 0;
  int loss_count = 0;
  std::vector<const Stream1Sample*> batch(batch_size);
  const auto validate = [&] {
    if (validation_.empty()) return;
    p.validation_nll = mean_nll(validation_);
    if (p.validation_nll < best_validation_nll_) {
      best_validation_nll_ = p.validation_nll;
      best_ = model_.to_file();
    }
  };
  while (step_ < steps) {
    if (config_.time_budget_s() > 0 && elapsed_s() > config_.time_budget_s()) {
      result.stopped_by_time_budget = true;
      break;
    }
    // The batch depends on the seed and the step only: resuming draws the same batches.
    std::mt19937_64 rng(config_.seed() * 0x9e3779b97f4a7c15ULL + static_cast<std::uint64_t>(step_));
    std::uniform_int_distribution<std::size_t> pick(0, train_.size() - 1);
    for (auto& b : batch) b = &train_[pick(rng)];
    const double progress_share = static_cast<double>(step_) / steps;
    optimizer_->set_learning_rate(config_.learning_rate() * (1.0 - (1.0 - config_.final_learning_rate_share()) * progress_share));
    const bool nll = step_ >= config_.mse_steps();
    loss_sum += batch_loss(batch, nll, true);
    ++loss_count;
    nn::clip_gradients(model_.parameters(), config_.clip_norm());
    optimizer_->step();
    ++step_;
    // The warm-up's models are not candidates: their variances are untrained.
    if (nll && config_.validate_every_steps() > 0 && step_ % config_.validate_every_steps() == 0) validate();
    if (checkpoint && config_.checkpoint_every_steps() > 0 && step_ % config_.checkpoint_every_steps() == 0) {
      checkpoint(checkpoint_file(step_));
    }
    if (progress && (step_ % report_every == 0 || step_ == steps)) {
      p.step = step_;
      p.nll = nll;
      p.loss = loss_sum / loss_count;
      p.elapsed_s = elapsed_s();
      p.eta_s = p.elapsed_s / (step_ - first_step) * (steps - step_);
      if (config_.time_budget_s() > 0) p.eta_s = std::min(p.eta_s, std::max(0.0, config_.time_budget_s() - p.elapsed_s));
      progress(p);
      loss_sum = 0;
      loss_count = 0;
    }
  }
  validate();
  if (validation_.empty()) best_ = model_.to_file();
  if (checkpoint) checkpoint(checkpoint_file(step_));
  result.best = best_;
  result.steps_done = step_;
  result.best_validation_nll = best_validation_nll_;
  result.elapsed_s = elapsed_s();
  result.samples_per_s = static_cast<double>(step_ - first_step) * static_cast<double>(batch_size) / std::max(result.elapsed_s, 1e-9);
  return result;
}

}  // namespace roadcast::learned

#include "train/trainer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

namespace roadcast::train {
namespace {

std::unique_ptr<nn::Optimizer> make_optimizer(const config::TrainingSchedule& c, std::vector<nn::Parameter*> params) {
  if (c.optimizer() == config::TrainingSchedule::RMSPROP) return std::make_unique<nn::RmsProp>(std::move(params), c.learning_rate());
  return std::make_unique<nn::Adam>(std::move(params), c.learning_rate());
}

}  // namespace

Trainer::Trainer(const config::TrainingSchedule& schedule, TrainingTask& task)
    : schedule_(schedule),
      task_(task),
      optimizer_(make_optimizer(schedule, task.parameters())),
      select_by_(task.selected_by()),
      best_score_(std::numeric_limits<double>::infinity()) {
  if (task_.train_size() == 0) throw std::invalid_argument("training: no training samples");
  if (schedule_.batch_size() < 1 || schedule_.steps() < 1) throw std::invalid_argument("training: batch_size and steps must be positive");
  const std::vector<std::string> names = task_.error_names();
  if (!select_by_.empty() && std::find(names.begin(), names.end(), select_by_) == names.end()) {
    throw std::invalid_argument("training: the task keeps its best model by " + select_by_ + ", which it does not measure");
  }
  best_ = task_.to_file();
}

double Trainer::selection_score(const ValidationScore& score) const {
  if (select_by_.empty()) return score.loss;
  const auto it = score.errors.find(select_by_);
  return it == score.errors.end() ? std::numeric_limits<double>::quiet_NaN() : it->second;
}

model::ModelFile Trainer::checkpoint_file(int step) {
  model::ModelFile f = task_.to_file();
  model::TrainingState& state = *f.mutable_training_state();
  state.set_step(static_cast<std::uint64_t>(step));
  optimizer_->save_state(state);
  state.set_best_validation_loss(best_score_);
  *state.mutable_best_weights() = best_.weights();
  return f;
}

void Trainer::resume(const model::ModelFile& checkpoint) {
  if (!checkpoint.has_training_state()) throw std::runtime_error("resume: the file is a model, not a checkpoint");
  task_.restore(checkpoint);
  optimizer_->load_state(checkpoint.training_state());
  step_ = static_cast<int>(checkpoint.training_state().step());
  best_score_ = checkpoint.training_state().best_validation_loss();
  best_ = task_.to_file();
  *best_.mutable_weights() = checkpoint.training_state().best_weights();
}

TrainingResult Trainer::train(const ProgressCallback& progress, const CheckpointCallback& checkpoint, int report_every) {
  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  const auto elapsed_s = [&] { return std::chrono::duration<double>(clock::now() - start).count(); };
  const int steps = schedule_.steps();
  const int first_step = step_;
  const std::size_t batch_size = std::min<std::size_t>(static_cast<std::size_t>(schedule_.batch_size()), task_.train_size());
  TrainingResult result;
  TrainingProgress p;
  p.steps = steps;
  double loss_sum = 0, curve_loss_sum = 0;
  int loss_count = 0, curve_loss_count = 0;
  std::vector<std::size_t> batch(batch_size);
  const auto validate = [&] {
    p.validation = task_.validate();
    if (std::isnan(p.validation.loss)) return;
    result.curve.push_back(
        {step_, curve_loss_count > 0 ? curve_loss_sum / curve_loss_count : std::numeric_limits<double>::quiet_NaN(), p.validation});
    curve_loss_sum = 0;
    curve_loss_count = 0;
    const double score = selection_score(p.validation);
    if (score < best_score_) {
      best_score_ = score;
      best_validation_ = p.validation;
      best_step_ = step_;
      best_ = task_.to_file();
    }
  };
  while (step_ < steps) {
    if (schedule_.time_budget_s() > 0 && elapsed_s() > schedule_.time_budget_s()) {
      result.stopped_by_time_budget = true;
      break;
    }
    // The batch depends on the seed and the step only: resuming draws the same batches.
    std::mt19937_64 rng(schedule_.seed() * 0x9e3779b97f4a7c15ULL + static_cast<std::uint64_t>(step_));
    std::uniform_int_distribution<std::size_t> pick(0, task_.train_size() - 1);
    for (auto& b : batch) b = pick(rng);
    // Down over the steps, or over the time budget when that ends training first: a run stopped
    // by its budget ends at the final rate too, as a recipe of fixed steps does.
    double share = static_cast<double>(step_) / steps;
    if (schedule_.time_budget_s() > 0) share = std::min(1.0, std::max(share, elapsed_s() / schedule_.time_budget_s()));
    optimizer_->set_learning_rate(schedule_.learning_rate() * (1.0 - (1.0 - schedule_.final_learning_rate_share()) * share));
    const bool warm_up = step_ < schedule_.warm_up_steps();
    const double loss = task_.train_loss(batch, warm_up, true);
    loss_sum += loss;
    ++loss_count;
    if (!warm_up) {
      curve_loss_sum += loss;
      ++curve_loss_count;
    }
    nn::clip_gradients(task_.parameters(), schedule_.clip_norm());
    optimizer_->step();
    ++step_;
    if (!warm_up && schedule_.validate_every_steps() > 0 && step_ % schedule_.validate_every_steps() == 0) validate();
    if (checkpoint && schedule_.checkpoint_every_steps() > 0 && step_ % schedule_.checkpoint_every_steps() == 0) {
      checkpoint(checkpoint_file(step_));
    }
    if (progress && (step_ % report_every == 0 || step_ == steps)) {
      p.step = step_;
      p.warm_up = warm_up;
      p.loss = loss_sum / loss_count;
      p.elapsed_s = elapsed_s();
      p.eta_s = p.elapsed_s / (step_ - first_step) * (steps - step_);
      if (schedule_.time_budget_s() > 0) p.eta_s = std::min(p.eta_s, std::max(0.0, schedule_.time_budget_s() - p.elapsed_s));
      progress(p);
      loss_sum = 0;
      loss_count = 0;
    }
  }
  if (result.curve.empty() || result.curve.back().step != step_) validate();
  if (std::isnan(p.validation.loss)) best_ = task_.to_file();
  if (checkpoint) checkpoint(checkpoint_file(step_));
  result.best = best_;
  result.steps_done = step_;
  result.best_validation_score = best_score_;
  result.best_validation = best_validation_;
  result.best_step = best_step_;
  result.elapsed_s = elapsed_s();
  result.samples_per_s = static_cast<double>(step_ - first_step) * static_cast<double>(batch_size) / std::max(result.elapsed_s, 1e-9);
  return result;
}

}  // namespace roadcast::train

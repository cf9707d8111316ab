// What the training loop (trainer.h) trains: a model, a loss over batches of its training
// samples, a validation score to choose the best model by, and its model file.
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "model.pb.h"
#include "nn/parameter.h"

namespace roadcast::train {

// One validation pass: the loss the task minimises and, where the task has them, errors in its
// outputs' units by name (stream 1: "ade_m", "fde_m" of the most likely mode, "min_fde_m" over
// all modes). NaN and none without validation samples.
struct ValidationScore {
  double loss = std::numeric_limits<double>::quiet_NaN();
  std::map<std::string, double> errors;
};

class TrainingTask {
 public:
  virtual ~TrainingTask() = default;
  virtual std::size_t train_size() const = 0;
  virtual std::vector<nn::Parameter*> parameters() = 0;
  // The mean loss of the training samples `batch` (indices); warm_up selects the warm-up loss
  // where the task has one. With backward, the gradient accumulates in the parameters.
  virtual double train_loss(const std::vector<std::size_t>& batch, bool warm_up, bool backward) = 0;
  virtual ValidationScore validate() = 0;
  // The names validate() fills in its errors.
  virtual std::vector<std::string> error_names() const { return {}; }
  // Which of them keeps the best model; empty: the loss.
  virtual std::string selected_by() const { return ""; }
  virtual model::ModelFile to_file() = 0;
  // Loads the weights of a file of this task's architecture (std::runtime_error otherwise).
  virtual void restore(const model::ModelFile& file) = 0;
  // What is fitted after training, on the validation samples, into the best model's file (stream 1:
  // its sigma scale per step); returns notes for the log. Nothing by default.
  virtual std::vector<std::string> calibrate(model::ModelFile& /*best*/) { return {}; }
};

// Evaluation passes (no gradients) go through the network in batches of this many samples.
inline constexpr std::size_t kEvaluationBatch = 512;

// Calls each_batch(batch) for `samples` in order, kEvaluationBatch pointers at a time.
template <typename Sample, typename EachBatch>
void for_each_batch(const std::vector<Sample>& samples, EachBatch each_batch) {
  std::vector<const Sample*> batch;
  for (std::size_t start = 0; start < samples.size(); start += kEvaluationBatch) {
    batch.clear();
    for (std::size_t k = start; k < std::min(samples.size(), start + kEvaluationBatch); ++k) batch.push_back(&samples[k]);
    each_batch(batch);
  }
}

// The mean of a per-sample loss over `samples` evaluated in batches: loss_of(batch) returns the
// mean over the batch of pointers it is given. NaN without samples.
template <typename Sample, typename LossOf>
double batched_mean(const std::vector<Sample>& samples, LossOf loss_of) {
  if (samples.empty()) return std::numeric_limits<double>::quiet_NaN();
  double total = 0;
  for_each_batch(samples, [&](const std::vector<const Sample*>& batch) { total += loss_of(batch) * static_cast<double>(batch.size()); });
  return total / static_cast<double>(samples.size());
}

}  // namespace roadcast::train

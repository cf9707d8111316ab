// The training loop every stream shares: mini-batches drawn by seed and step (so a resumed run
// draws what the uninterrupted one would), an optional warm-up loss, Adam or RMSprop with a
// linearly falling learning rate and global-norm clipping, checkpoints that resume exactly, and
// the model of lowest validation loss kept.
#pragma once

#include <functional>
#include <memory>

#include "learned/training_task.h"
#include "nn/optimizer.h"
#include "train_config.pb.h"

namespace roadcast::learned {

struct TrainingProgress {
  int step = 0;   // optimizer steps done
  int steps = 0;  // planned
  bool warm_up = false;
  double loss = 0.0;             // mean over the steps since the previous report
  double validation_loss = 0.0;  // last computed; NaN before the first or without validation
  double elapsed_s = 0.0;
  double eta_s = 0.0;
};

struct TrainingResult {
  model::ModelFile best;  // lowest validation loss (the last model without validation)
  int steps_done = 0;
  bool stopped_by_time_budget = false;
  double best_validation_loss = 0.0;
  double elapsed_s = 0.0;
  double samples_per_s = 0.0;  // training sequences through forward and backward per second
};

class Trainer {
 public:
  Trainer(const config::TrainingSchedule& schedule, TrainingTask& task);

  // Continues from a checkpoint written by this trainer's checkpoint callback.
  void resume(const model::ModelFile& checkpoint);

  using ProgressCallback = std::function<void(const TrainingProgress&)>;
  using CheckpointCallback = std::function<void(const model::ModelFile&)>;
  // Trains to schedule.steps or the time budget, reporting about every report_every steps.
  TrainingResult train(const ProgressCallback& progress, const CheckpointCallback& checkpoint, int report_every = 20);

 private:
  model::ModelFile checkpoint_file(int step);

  config::TrainingSchedule schedule_;
  TrainingTask& task_;
  std::unique_ptr<nn::Optimizer> optimizer_;
  int step_ = 0;
  double best_validation_loss_;
  model::ModelFile best_;
};

}  // namespace roadcast::learned

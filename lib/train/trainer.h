// The training loop every stream shares: mini-batches drawn by seed and step (so a resumed run
// draws what the uninterrupted one would), an optional warm-up loss, Adam or RMSprop with a
// linearly falling learning rate and global-norm clipping, checkpoints that resume exactly, and
// the model of the lowest validation score (the task's selected_by()) kept, with the curve of
// training loss and validation scores that led to it.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "nn/optimizer.h"
#include "train/training_task.h"
#include "train_config.pb.h"

namespace roadcast::train {

struct TrainingProgress {
  int step = 0;   // optimizer steps done
  int steps = 0;  // planned
  bool warm_up = false;
  double loss = 0.0;           // mean over the steps since the previous report
  ValidationScore validation;  // the last computed; NaN before the first or without validation
  double elapsed_s = 0.0;
  double eta_s = 0.0;
};

// One validation of a run: its step, the mean training loss of the steps since the previous one
// (the warm-up's loss excluded), and the scores.
struct CurvePoint {
  int step = 0;
  double train_loss = 0.0;
  ValidationScore validation;
};

struct TrainingResult {
  model::ModelFile best;  // lowest validation score (the last model without validation)
  int steps_done = 0;
  bool stopped_by_time_budget = false;
  double best_validation_score = 0.0;  // of the task's selected_by()
  int best_step = 0;                   // 0 when resumed past it
  ValidationScore best_validation;     // all of the best model's; empty when resumed past it
  std::vector<CurvePoint> curve;       // this run's validations (after a resume, from there on)
  double elapsed_s = 0.0;
  double samples_per_s = 0.0;  // training sequences through forward and backward per second
};

class Trainer {
 public:
  // Throws std::invalid_argument when the task does not measure what it selects by.
  Trainer(const config::TrainingSchedule& schedule, TrainingTask& task);

  // Continues from a checkpoint written by this trainer's checkpoint callback.
  void resume(const model::ModelFile& checkpoint);

  using ProgressCallback = std::function<void(const TrainingProgress&)>;
  using CheckpointCallback = std::function<void(const model::ModelFile&)>;
  // Trains to schedule.steps or the time budget, reporting about every report_every steps.
  TrainingResult train(const ProgressCallback& progress, const CheckpointCallback& checkpoint, int report_every = 20);

 private:
  model::ModelFile checkpoint_file(int step);
  double selection_score(const ValidationScore& score) const;

  config::TrainingSchedule schedule_;
  TrainingTask& task_;
  std::unique_ptr<nn::Optimizer> optimizer_;
  int step_ = 0;
  std::string select_by_;  // a name in ValidationScore::errors; empty: the loss
  double best_score_;
  ValidationScore best_validation_;
  int best_step_ = 0;
  model::ModelFile best_;
};

}  // namespace roadcast::train

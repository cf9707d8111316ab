// Training stream 1: mini-batches drawn by seed and step (so a resumed run draws what the
// uninterrupted one would), a mean-squared-error warm-up of the means, then the Gaussian NLL;
// Adam or RMSprop with a linearly falling learning rate and global-norm clipping; checkpoints
// that resume exactly; and the model of lowest validation NLL kept.
#pragma once

#include <functional>
#include <vector>

#include "learned/stream1_model.h"
#include "learned/stream1_sample.h"
#include "nn/optimizer.h"
#include "model.pb.h"
#include "train_config.pb.h"

namespace roadcast::learned {

struct TrainingProgress {
  int step = 0;   // optimizer steps done
  int steps = 0;  // planned
  bool nll = false;             // the loss is the NLL (false: the MSE warm-up)
  double loss = 0.0;            // mean over the last steps since the previous report
  double validation_nll = 0.0;  // last computed; NaN before the first or without validation
  double elapsed_s = 0.0;
  double eta_s = 0.0;
};

struct TrainingResult {
  model::ModelFile best;       // lowest validation NLL (the last model without validation)
  int steps_done = 0;
  bool stopped_by_time_budget = false;
  double best_validation_nll = 0.0;
  double elapsed_s = 0.0;
  double samples_per_s = 0.0;  // training sequences through forward and backward per second
};

class Stream1Trainer {
 public:
  Stream1Trainer(const config::Stream1TrainConfig& config, Stream1Model model, std::vector<Stream1Sample> train,
                 std::vector<Stream1Sample> validation);

  // Continues from a checkpoint written by this trainer's checkpoint callback.
  void resume(const model::ModelFile& checkpoint);

  using ProgressCallback = std::function<void(const TrainingProgress&)>;
  using CheckpointCallback = std::function<void(const model::ModelFile&)>;
  // Trains to config.steps or the time budget, reporting about every report_every steps.
  TrainingResult train(const ProgressCallback& progress, const CheckpointCallback& checkpoint, int report_every = 20);

  // Mean NLL per step and sample over `samples`, in batches (no gradients kept).
  double mean_nll(const std::vector<Stream1Sample>& samples);

 private:
  double batch_loss(const std::vector<const Stream1Sample*>& batch, bool nll, bool backward);
  model::ModelFile checkpoint_file(int step);

  config::Stream1TrainConfig config_;
  Stream1Model model_;
  std::vector<Stream1Sample> train_;
  std::vector<Stream1Sample> validation_;
  std::unique_ptr<nn::Optimizer> optimizer_;
  int step_ = 0;
  double best_validation_nll_;
  model::ModelFile best_;
};

}  // namespace roadcast::learned

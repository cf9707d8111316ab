// From a TrainConfig and the selected scenes to a ready training task: windows, features, the
// constant-velocity reference (k chosen on the training windows when the config leaves it 0),
// normalization, stream 2's spectral sequences, and the spectral-cluster targets when stream 1 is
// regularized (the behavior classifier: train/behavior_training.h). What it found is returned as lines to log and metrics to store in the
// model file.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "data/dataset_selection.h"
#include "data/trajectory_window.h"
#include "train/training_task.h"
#include "train_config.pb.h"

namespace roadcast::train {

struct PreparedTraining {
  std::unique_ptr<train::TrainingTask> task;
  std::string label;                                               // "stream 1", "stream 2", "behavior"
  std::string validation_loss_name;                                // "nll", "mse", "cross_entropy"
  std::vector<std::string> notes;                                  // for the log
  std::vector<std::pair<std::string, double>> validation_metrics;  // e.g. the persistence baseline's MSE
};

// The windows the config's stream trains on: the data's widths and stride, and stream 1's
// neighbours when it reads graph context.
data::WindowOptions training_window_options(const config::TrainConfig& config);

// Throws std::runtime_error when there are no training windows, a stream 2 model does not fit or
// stream1.calibration_folds does not fit the training scenes.
PreparedTraining prepare_training(const config::TrainConfig& config, const data::SelectedScenes& scenes);

}  // namespace roadcast::train

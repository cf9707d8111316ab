// Stream 1's sigma calibration on windows that stand for unseen files. The validation share of one
// split is a few files (ApolloScape: 6), and files differ more than windows do (its test files'
// 2-sigma coverage ranged 58 to 95 % under one model), so a factor fitted on them does not carry
// to other files. With calibration_folds N: the training scenes are dealt into N folds; per fold,
// a model trained by the same recipe (same steps, same validation selection) on the other folds
// is scored on the fold's windows, so every training window is scored once by a model that never
// trained on its file; the squared Mahalanobis distances of all folds are pooled into one factor
// per step (train/sigma_calibration.h), applied to the model trained on every training scene.
// The fold models train on (N - 1) / N of the scenes, so the factor leans a little wide.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "data/dataset_selection.h"
#include "inference/stream1_features.h"
#include "train/trainer.h"
#include "train/training_task.h"
#include "train_config.pb.h"

namespace roadcast::train {

// The scenes (indices into `scenes`) of each of `folds` folds: dealt in turn in the order of their
// names, so every scene is in exactly one fold and fold sizes differ by one at most. Throws
// std::invalid_argument when there are fewer scenes than folds or fewer than two folds.
std::vector<std::vector<std::size_t>> calibration_folds(const std::vector<core::Scene>& scenes, int folds);

using FoldProgress = std::function<void(int fold, int folds, const train::TrainingProgress&)>;

struct OutOfFoldCorrection {
  Eigen::VectorXd factor;   // per predicted step, on the sigmas of models trained by the recipe
  std::size_t windows = 0;  // the training windows scored, each once
};

// The out-of-fold factor for `config`'s recipe (stream1.calibration_folds folds) on a model of
// `geometry` (the final model's: its constant-velocity reference is reused).
OutOfFoldCorrection out_of_fold_sigma_correction(const config::TrainConfig& config, const data::SelectedScenes& scenes,
                                                 const inference::Stream1Geometry& geometry, const FoldProgress& progress);

// What is fitted after training into the best model's file: for stream 1 with calibrate_sigma, the
// sigma scale, out of fold when stream1.calibration_folds is 2 or more (above), otherwise on the
// validation windows (the task's own calibrate()). Returns notes for the log.
std::vector<std::string> calibrate(const config::TrainConfig& config, const data::SelectedScenes& scenes, train::TrainingTask& task,
                                   model::ModelFile& best, const FoldProgress& progress);

}  // namespace roadcast::train

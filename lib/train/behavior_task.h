// Training the learned behavior classifier: cross-entropy against the true label, each class
// weighted by the inverse of its share of the training samples, so the loss is that of the
// weighted (balanced) accuracy it is scored by; the model of the lowest validation
// weighted_error (1 - weighted accuracy) is kept.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "inference/behavior_classifier_model.h"
#include "train/training_task.h"

namespace roadcast::train {

struct BehaviorSample {
  Eigen::VectorXd features;  // behavior::behavior_features()
  behavior::BehaviorLabel truth = behavior::BehaviorLabel::kNeutral;
};

// The mean and spread of each feature over the samples; a constant feature gets spread 1.
// Throws on no samples.
inference::FeatureScaling feature_scaling(const std::vector<BehaviorSample>& samples);

class BehaviorTask : public TrainingTask {
 public:
  // Throws std::invalid_argument on no training samples.
  BehaviorTask(inference::BehaviorClassifierModel model, std::vector<BehaviorSample> train, std::vector<BehaviorSample> validation);

  std::size_t train_size() const override { return train_.size(); }
  std::vector<nn::Parameter*> parameters() override { return model_.parameters(); }
  double train_loss(const std::vector<std::size_t>& batch, bool warm_up, bool backward) override;
  ValidationScore validate() override;
  std::vector<std::string> error_names() const override { return {"weighted_error"}; }
  std::string selected_by() const override { return "weighted_error"; }
  model::ModelFile to_file() override { return model_.to_file(); }
  void restore(const model::ModelFile& file) override;

  const std::vector<double>& class_weights() const { return class_weights_; }

 private:
  double loss(const std::vector<const BehaviorSample*>& batch, bool backward);
  // The batch's class-weighted cross-entropy from its logits (the forward pass already made).
  double loss_of(const Eigen::MatrixXd& logits, const std::vector<const BehaviorSample*>& batch, bool backward);

  inference::BehaviorClassifierModel model_;
  std::vector<BehaviorSample> train_;
  std::vector<BehaviorSample> validation_;
  std::vector<double> class_weights_;  // per BehaviorLabel, mean 1 over the training samples
};

}  // namespace roadcast::train

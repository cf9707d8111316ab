// Training stream 1, winner takes all: per sample, the mode whose means lie closest to the truth
// (least summed displacement over the horizon) is the winner. The loss of a batch is the winner's
// Gaussian NLL in metres (agent frame), after a warm-up of its means' squared error, plus the
// spectral-cluster term on the winner where the sample carries cluster targets and the
// regularization is enabled, plus mode_loss_weight times the cross-entropy of the mode logits
// against the winner. Winner takes all rather than the mixture NLL: the mixture's gradient
// reaches every mode by its responsibility, which lets the modes collapse onto one another; a
// winner trained alone specializes, and the logits learn how often each mode wins, which is
// what its probability is scored as. Validation: the same without the regularizer.
#pragma once

#include <string>
#include <vector>

#include "inference/stream1_model.h"
#include "train/stream1_sample.h"
#include "train/training_task.h"
#include "train_config.pb.h"

namespace roadcast::train {

struct ModeTraining {
  double mode_loss_weight = 1.0;
  // Mode 0 is the anchor: trained on every sample (a unimodal forecast), the others winner takes
  // all; a sample won by another mode trains that one too. The logits learn the winner either way.
  bool anchored = false;
  // With the anchor: another mode wins a sample only when its summed displacement is below (1 -
  // anchor_margin) times the anchor's.
  double anchor_margin = 0.0;
  bool calibrate_sigma = false;
  std::string select_best_by;  // one of Stream1Task::error_names(), or empty for the loss
};

class Stream1Task : public TrainingTask {
 public:
  Stream1Task(inference::Stream1Model model, std::vector<Stream1Sample> train, std::vector<Stream1Sample> validation,
              config::SpectralRegularizationConfig regularization = {}, ModeTraining training = {});

  std::size_t train_size() const override { return train_.size(); }
  std::vector<nn::Parameter*> parameters() override { return model_.parameters(); }
  double train_loss(const std::vector<std::size_t>& batch, bool warm_up, bool backward) override;
  // The loss, and the most likely mode's ADE and FDE and the least FDE of all modes, in metres.
  ValidationScore validate() override;
  std::vector<std::string> error_names() const override { return {"ade_m", "fde_m", "min_fde_m"}; }
  std::string selected_by() const override { return training_.select_best_by; }
  model::ModelFile to_file() override { return model_.to_file(); }
  void restore(const model::ModelFile& file) override;
  // With calibrate_sigma: the sigma scale per step (train/sigma_calibration.h) on the validation samples.
  std::vector<std::string> calibrate(model::ModelFile& best) override;

  // The loss of a batch, with the regularizer when enabled (what training minimises after the warm-up).
  double loss(const std::vector<const Stream1Sample*>& batch, bool warm_up, bool regularize, bool backward);
  inference::Stream1Model& model() { return model_; }
  const inference::Stream1Model& model() const { return model_; }
  const std::vector<Stream1Sample>& train_samples() const { return train_; }
  const std::vector<Stream1Sample>& validation_samples() const { return validation_; }

 private:
  std::vector<Eigen::MatrixXd> forward(const std::vector<const Stream1Sample*>& batch);
  // The loss of a batch from its forward pass (out and the model's mode logits).
  double loss_of(const std::vector<const Stream1Sample*>& batch, const std::vector<Eigen::MatrixXd>& out, bool warm_up, bool regularize,
                 bool backward);
  // b1 |mu - mu_c| + b2 |sigma - sigma_c| averaged over the batch at one step; adds its gradient to d.
  double cluster_term(const std::vector<const Stream1Sample*>& batch, int step, const Eigen::MatrixXd& out, Eigen::MatrixXd& d) const;

  // The loss of batch[columns[i]] assigned to mode modes[i] at every step (the means' squared error
  // in the warm-up, else the NLL and the regularizer), as a share of the whole batch; its gradient
  // is added into d_out.
  double assigned_loss(const std::vector<const Stream1Sample*>& batch, const std::vector<Eigen::Index>& columns,
                       const std::vector<int>& modes, const std::vector<Eigen::MatrixXd>& out, bool warm_up, bool regularize,
                       std::vector<Eigen::MatrixXd>& d_out);
  // Per sample, the mode of least summed displacement from its truth.
  std::vector<int> winners(const std::vector<const Stream1Sample*>& batch, const std::vector<Eigen::MatrixXd>& out) const;

  inference::Stream1Model model_;
  std::vector<Stream1Sample> train_;
  std::vector<Stream1Sample> validation_;
  config::SpectralRegularizationConfig regularization_;
  ModeTraining training_;
};

}  // namespace roadcast::train

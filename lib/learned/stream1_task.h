// Training stream 1: the loss of a batch is the Gaussian NLL in metres (agent frame), after a
// warm-up of the means' squared error, plus the spectral-cluster term on samples that carry
// cluster targets when the regularization is enabled. Validation: the NLL alone.
#pragma once

#include <vector>

#include "learned/stream1_model.h"
#include "learned/stream1_sample.h"
#include "learned/training_task.h"
#include "train_config.pb.h"

namespace roadcast::learned {

class Stream1Task : public TrainingTask {
 public:
  Stream1Task(Stream1Model model, std::vector<Stream1Sample> train, std::vector<Stream1Sample> validation,
              config::SpectralRegularizationConfig regularization = {});

  std::size_t train_size() const override { return train_.size(); }
  std::vector<nn::Parameter*> parameters() override { return model_.parameters(); }
  double train_loss(const std::vector<std::size_t>& batch, bool warm_up, bool backward) override;
  double validation_loss() override { return mean_nll(validation_); }
  model::ModelFile to_file() override { return model_.to_file(); }
  void restore(const model::ModelFile& file) override;

  // Mean NLL per step and sample, in batches, no gradients.
  double mean_nll(const std::vector<Stream1Sample>& samples);
  // The NLL of a batch, with the regularizer when enabled (what training minimises after the warm-up).
  double loss(const std::vector<const Stream1Sample*>& batch, bool warm_up, bool regularize, bool backward);
  Stream1Model& model() { return model_; }

 private:
  // b1 |mu - mu_c| + b2 |sigma - sigma_c| averaged over the batch at one step; adds its gradient to d.
  double cluster_term(const std::vector<const Stream1Sample*>& batch, int step, const Eigen::MatrixXd& out,
                      Eigen::MatrixXd& d) const;

  Stream1Model model_;
  std::vector<Stream1Sample> train_;
  std::vector<Stream1Sample> validation_;
  config::SpectralRegularizationConfig regularization_;
};

}  // namespace roadcast::learned

// Calibrating stream 1's uncertainty after training: per future step, one factor on every mode's
// sigmas, chosen on held-out windows so that the share of true positions inside the most likely
// mode's 2-sigma ellipse is what a Gaussian promises, 1 - exp(-2) = 86.5 %. A Gaussian's squared
// Mahalanobis distance m2 scales as 1 / c^2 when its sigmas scale by c, so c = sqrt(q / 4) with q
// the 86.5 % quantile of m2 over the windows. Trained by NLL on the winning mode, the most likely
// mode's sigmas are those of a mode that was the closest: they run too narrow for the windows
// where another mode was (Argoverse: 83 to 85 % inside at 1 to 3 s).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "inference/stream1_model.h"
#include "train/stream1_sample.h"
#include "train/training_task.h"

namespace roadcast::train {

inline constexpr double kTwoSigmaCoverage = 0.8646647167633873;  // 1 - exp(-2)

// Per predicted step, the squared Mahalanobis distances of true positions from a model's most
// likely mode, pooled over the windows (and the models) added.
class MahalanobisPool {
 public:
  explicit MahalanobisPool(int predicted_steps);
  // Each sample's true position at every step against the model's most likely mode, as the model
  // stands (its current sigma scale included). The model's steps must be the pool's.
  void add(inference::Stream1Model& model, const std::vector<Stream1Sample>& samples);
  std::size_t windows() const { return m2_.front().size(); }
  // The factor per step on the sigmas of the models added that puts `coverage` of the pooled true
  // positions inside the 2-sigma ellipse. Throws std::invalid_argument when the pool is empty.
  Eigen::VectorXd correction(double coverage = kTwoSigmaCoverage) const;

 private:
  std::vector<std::vector<double>> m2_;  // per step
};

// Multiplies a stream 1 model file's sigma scale by `correction` (one factor per step, measured on
// the file's model as it stands); returns the new scale.
Eigen::VectorXd apply_sigma_correction(model::ModelFile& file, const Eigen::VectorXd& correction);

}  // namespace roadcast::train

#include "train/sigma_calibration.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "nn/gaussian_head.h"

namespace roadcast::train {

MahalanobisPool::MahalanobisPool(int predicted_steps) : m2_(static_cast<std::size_t>(std::max(predicted_steps, 1))) {}

void MahalanobisPool::add(inference::Stream1Model& model, const std::vector<Stream1Sample>& samples) {
  const int steps = model.geometry().predicted_steps;
  if (static_cast<std::size_t>(steps) != m2_.size())
    throw std::invalid_argument("MahalanobisPool: the model predicts another number of steps");
  for_each_batch(samples, [&](const std::vector<const Stream1Sample*>& batch) {
    std::vector<const inference::Stream1Observation*> observations;
    for (const Stream1Sample* sample : batch) observations.push_back(&sample->observation);
    const std::vector<Eigen::MatrixXd> out = model.forward(observations);
    const Eigen::MatrixXd& logits = model.mode_logits();
    for (std::size_t j = 0; j < batch.size(); ++j) {
      const Eigen::Index col = static_cast<Eigen::Index>(j);
      Eigen::Index best = 0;
      logits.col(col).maxCoeff(&best);
      for (int s = 0; s < steps; ++s) {
        const nn::Gaussian2 g = nn::gaussian_from_raw(
            out[static_cast<std::size_t>(s)].col(col).segment<inference::kGaussianOutputs>(inference::kGaussianOutputs * best));
        const Eigen::Vector2d truth = batch[j]->target_m.col(s);
        m2_[static_cast<std::size_t>(s)].push_back(nn::mahalanobis2(g, truth.x(), truth.y()));
      }
    }
  });
}

Eigen::VectorXd MahalanobisPool::correction(double coverage) const {
  if (windows() == 0) throw std::invalid_argument("sigma calibration: no windows");
  Eigen::VectorXd factor(static_cast<Eigen::Index>(m2_.size()));
  for (std::size_t s = 0; s < m2_.size(); ++s) {
    std::vector<double> v = m2_[s];
    const std::size_t at = std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(coverage * static_cast<double>(v.size()))) - 1);
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(at), v.end());
    // A quantile of 0 (every truth on the mean) would scale sigma to 0: keep a floor.
    factor(static_cast<Eigen::Index>(s)) = std::sqrt(std::max(v[at], 1e-12) / 4.0);
  }
  return factor;
}

Eigen::VectorXd apply_sigma_correction(model::ModelFile& file, const Eigen::VectorXd& correction) {
  inference::Stream1Model m = inference::Stream1Model::from_file(file);
  const Eigen::VectorXd scale = m.sigma_scale().cwiseProduct(correction);
  m.set_sigma_scale(scale);
  *file.mutable_normalization() = m.to_file().normalization();
  return scale;
}

}  // namespace roadcast::train

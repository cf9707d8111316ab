#include "learned/sigma_calibration.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "nn/gaussian_head.h"

namespace roadcast::learned {

Eigen::VectorXd calibrated_sigma_scale(Stream1Model& model, const std::vector<Stream1Sample>& samples, double coverage) {
  if (samples.empty()) throw std::invalid_argument("calibrated_sigma_scale: no samples");
  const int steps = model.geometry().predicted_steps;
  std::vector<std::vector<double>> m2(static_cast<std::size_t>(steps));
  constexpr std::size_t kBatch = 512;
  for (std::size_t start = 0; start < samples.size(); start += kBatch) {
    std::vector<const Stream1Observation*> batch;
    for (std::size_t k = start; k < std::min(samples.size(), start + kBatch); ++k) batch.push_back(&samples[k].observation);
    const std::vector<Eigen::MatrixXd> out = model.forward(batch);
    const Eigen::MatrixXd& logits = model.mode_logits();
    for (std::size_t j = 0; j < batch.size(); ++j) {
      const Eigen::Index col = static_cast<Eigen::Index>(j);
      Eigen::Index best = 0;
      logits.col(col).maxCoeff(&best);
      for (int s = 0; s < steps; ++s) {
        const nn::Gaussian2 g = nn::gaussian_from_raw(out[static_cast<std::size_t>(s)].col(col).segment<kGaussianOutputs>(kGaussianOutputs * best));
        const Eigen::Vector2d truth = samples[start + j].target_m.col(s);
        m2[static_cast<std::size_t>(s)].push_back(nn::mahalanobis2(g, truth.x(), truth.y()));
      }
    }
  }
  const Eigen::VectorXd current = model.sigma_scale();
  Eigen::VectorXd scale(steps);
  for (int s = 0; s < steps; ++s) {
    std::vector<double>& v = m2[static_cast<std::size_t>(s)];
    const std::size_t at = std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(coverage * static_cast<double>(v.size()))) - 1);
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(at), v.end());
    // A quantile of 0 (every truth on the mean) would scale sigma to 0: keep a floor.
    scale(s) = current(s) * std::sqrt(std::max(v[at], 1e-12) / 4.0);
  }
  return scale;
}

}  // namespace roadcast::learned

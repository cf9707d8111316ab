#include "forecast/gaussian_steps.h"

namespace roadcast::forecast {

GaussianSteps::GaussianSteps(const std::vector<GaussianStep>& steps) : GaussianSteps(steps.size()) {
  for (std::size_t s = 0; s < steps.size(); ++s) set(s, steps[s]);
}

void GaussianSteps::set(std::size_t s, const GaussianStep& g) {
  columns_[kMeanX * size_ + s] = g.mean_x_m;
  columns_[kMeanY * size_ + s] = g.mean_y_m;
  columns_[kSigmaX * size_ + s] = g.sigma_x_m;
  columns_[kSigmaY * size_ + s] = g.sigma_y_m;
  columns_[kRho * size_ + s] = g.rho;
}

}  // namespace roadcast::forecast

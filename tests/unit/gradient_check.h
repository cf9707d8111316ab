// Central-difference gradient checks for the nn tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>

#include <Eigen/Core>

namespace roadcast::nn {

// Worst relative difference between `analytic` and central differences of `loss` over every entry
// of `m` (restored afterwards).
inline double worst_relative_error(Eigen::MatrixXd& m, const Eigen::MatrixXd& analytic, const std::function<double()>& loss) {
  constexpr double eps = 1e-6;
  double worst = 0.0;
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    const double keep = m.data()[i];
    m.data()[i] = keep + eps;
    const double up = loss();
    m.data()[i] = keep - eps;
    const double down = loss();
    m.data()[i] = keep;
    const double numeric = (up - down) / (2 * eps);
    const double a = analytic.data()[i];
    worst = std::max(worst, std::abs(numeric - a) / std::max(1e-6, std::abs(numeric) + std::abs(a)));
  }
  return worst;
}

}  // namespace roadcast::nn

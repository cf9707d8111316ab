#include "eval/spread_fit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/QR>

namespace roadcast::eval {

SpreadLine fit_spread_line(const std::vector<double>& rmse_m, double step_s) {
  if (rmse_m.empty()) throw std::invalid_argument("fit_spread_line: no steps");
  const auto n = static_cast<Eigen::Index>(rmse_m.size());
  Eigen::MatrixXd a(n, 2);
  Eigen::VectorXd b(n);
  for (Eigen::Index s = 0; s < n; ++s) {
    a.row(s) << 1.0, static_cast<double>(s + 1) * step_s;
    b(s) = rmse_m[static_cast<std::size_t>(s)] / std::sqrt(2.0);
  }
  const Eigen::Vector2d line = a.colPivHouseholderQr().solve(b);
  return {std::max(line(0), 0.01), std::max(line(1), 0.0)};
}

}  // namespace roadcast::eval

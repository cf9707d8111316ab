#include "eval/trajectory_scorer.h"

#include <cmath>
#include <stdexcept>

namespace roadcast::eval {

double gaussian_nll(const forecast::GaussianStep& g, double x_m, double y_m, double* mahalanobis2) {
  const double zx = (x_m - g.mean_x_m) / g.sigma_x_m, zy = (y_m - g.mean_y_m) / g.sigma_y_m;
  const double one_minus_rho2 = 1.0 - g.rho * g.rho;
  const double m2 = (zx * zx + zy * zy - 2.0 * g.rho * zx * zy) / one_minus_rho2;
  if (mahalanobis2) *mahalanobis2 = m2;
  return std::log(2.0 * M_PI) + std::log(g.sigma_x_m) + std::log(g.sigma_y_m) + 0.5 * std::log(one_minus_rho2) + 0.5 * m2;
}

TrajectoryScorer::TrajectoryScorer(int predicted_steps, double miss_threshold_m)
    : steps_(predicted_steps), miss_threshold_m_(miss_threshold_m), squared_error_sum_m2_(static_cast<std::size_t>(predicted_steps), 0.0) {}

void TrajectoryScorer::add(const std::vector<forecast::GaussianStep>& forecast, const Eigen::Matrix2Xd& future_m) {
  if (static_cast<int>(forecast.size()) < steps_ || future_m.cols() != steps_) {
    throw std::invalid_argument("TrajectoryScorer: forecast or ground truth shorter than the horizon");
  }
  ++windows_;
  for (int s = 0; s < steps_; ++s) {
    const forecast::GaussianStep& g = forecast[static_cast<std::size_t>(s)];
    const double ex = g.mean_x_m - future_m(0, s), ey = g.mean_y_m - future_m(1, s);
    const double e2 = ex * ex + ey * ey;
    squared_error_sum_m2_[static_cast<std::size_t>(s)] += e2;
    displacement_sum_m_ += std::sqrt(e2);
    double m2 = 0;
    nll_sum_ += gaussian_nll(g, future_m(0, s), future_m(1, s), &m2);
    if (m2 <= 4.0) ++inside_2sigma_;
    if (s == steps_ - 1) {
      final_displacement_sum_m_ += std::sqrt(e2);
      if (std::sqrt(e2) > miss_threshold_m_) ++misses_;
    }
  }
}

report::MethodScore TrajectoryScorer::score(const std::string& method, const std::string& kind) const {
  report::MethodScore m;
  m.set_method(method);
  m.set_kind(kind);
  m.set_windows(windows_);
  if (windows_ == 0) return m;
  const double n = static_cast<double>(windows_), points = n * steps_;
  m.set_ade_m(displacement_sum_m_ / points);
  m.set_fde_m(final_displacement_sum_m_ / n);
  for (double sq : squared_error_sum_m2_) m.add_rmse_m(std::sqrt(sq / n));
  m.set_nll(nll_sum_ / points);
  m.set_coverage_2sigma(static_cast<double>(inside_2sigma_) / points);
  m.set_miss_rate(static_cast<double>(misses_) / n);
  return m;
}

}  // namespace roadcast::eval

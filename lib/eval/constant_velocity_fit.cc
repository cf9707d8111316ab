#include "eval/constant_velocity_fit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "eval/spread_fit.h"
#include "eval/trajectory_evaluation.h"

namespace roadcast::eval {
namespace {

// Per step: sum of squared errors and of displacement errors, over all windows.
struct Errors {
  std::vector<double> squared_m2;
  double displacement_m = 0;
  double points = 0;
};

Errors errors_of(const std::vector<data::TrajectoryWindow>& windows, std::int64_t step_ns, int k) {
  forecast::ConstantVelocityPredictor cv({k, 1.0, 0.0});
  const int steps = static_cast<int>(windows.front().future_m.cols());
  Errors e{std::vector<double>(static_cast<std::size_t>(steps), 0.0)};
  for (const data::TrajectoryWindow& w : windows) {
    const auto f = cv.predict_one(observed_track(w, step_ns), {step_ns, steps});
    if (!f) throw std::invalid_argument("constant velocity k=" + std::to_string(k) + " cannot observe a window");
    for (int s = 0; s < steps; ++s) {
      const double d2 = (Eigen::Vector2d((*f)[s].mean_x_m, (*f)[s].mean_y_m) - w.future_m.col(s)).squaredNorm();
      e.squared_m2[static_cast<std::size_t>(s)] += d2;
      e.displacement_m += std::sqrt(d2);
      e.points += 1;
    }
  }
  return e;
}

forecast::ConstantVelocityParameters sigma_line(const Errors& e, double windows, double step_s, int k) {
  std::vector<double> rmse_m;
  for (double sq : e.squared_m2) rmse_m.push_back(std::sqrt(sq / windows));
  const SpreadLine line = fit_spread_line(rmse_m, step_s);
  return {k, line.sigma0_m, line.growth_mps};
}

}  // namespace

forecast::ConstantVelocityParameters fit_constant_velocity_sigma(const std::vector<data::TrajectoryWindow>& train, std::int64_t step_ns,
                                                                 int k) {
  if (train.empty()) throw std::invalid_argument("fit_constant_velocity: no training windows");
  return sigma_line(errors_of(train, step_ns, k), static_cast<double>(train.size()), static_cast<double>(step_ns) * 1e-9, k);
}

ConstantVelocityFit fit_constant_velocity(const std::vector<data::TrajectoryWindow>& train, std::int64_t step_ns, int max_k) {
  if (train.empty()) throw std::invalid_argument("fit_constant_velocity: no training windows");
  const int cap = std::min<int>(max_k, static_cast<int>(train.front().observed_m.cols()) - 1);
  ConstantVelocityFit fit;
  int best_k = 1;
  Errors best;
  for (int k = 1; k <= cap; ++k) {
    Errors e = errors_of(train, step_ns, k);
    fit.train_ade_m.push_back(e.displacement_m / e.points);
    if (k == 1 || fit.train_ade_m.back() < fit.train_ade_m[static_cast<std::size_t>(best_k - 1)]) {
      best_k = k;
      best = std::move(e);
    }
  }
  fit.best = sigma_line(best, static_cast<double>(train.size()), static_cast<double>(step_ns) * 1e-9, best_k);
  return fit;
}

std::vector<data::TrajectoryWindow> spread_sample(const std::vector<data::TrajectoryWindow>& windows, std::size_t at_most) {
  if (at_most == 0 || windows.size() <= at_most) return windows;
  std::vector<data::TrajectoryWindow> out;
  out.reserve(at_most);
  for (std::size_t k = 0; k < at_most; ++k) out.push_back(windows[k * windows.size() / at_most]);
  return out;
}

}  // namespace roadcast::eval

// The spread sigma(t) = s0 + g t of a method's most likely mode, fitted on training windows: per
// step the maximum-likelihood isotropic sigma of its errors (E|e|^2 = 2 sigma^2, so the step's RMSE
// over sqrt 2), then a least-squares line through them. s0 is floored at 0.01 m, which keeps the
// density finite on perfectly predictable (synthetic) windows, and g at 0.
#pragma once

#include <vector>

namespace roadcast::eval {

struct SpreadLine {
  double sigma0_m = 0.0;
  double growth_mps = 0.0;
};

// rmse_m: the most likely mode's RMSE at each step, `step_s` apart (report::MethodScore::rmse_m).
SpreadLine fit_spread_line(const std::vector<double>& rmse_m, double step_s);

}  // namespace roadcast::eval

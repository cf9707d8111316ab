#include "lanes/acceleration_fit.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/stamp.h"

namespace roadcast::lanes {

namespace {

double det3(double a11, double a12, double a13, double a21, double a22, double a23, double a31, double a32, double a33) {
  return a11 * (a22 * a33 - a23 * a32) - a12 * (a21 * a33 - a23 * a31) + a13 * (a21 * a32 - a22 * a31);
}

}  // namespace

double fitted_acceleration_mps2(const forecast::Track& track, std::size_t steps, const map::Point2& velocity_mps, double prior_sigma_mps2) {
  const double speed_mps = std::hypot(velocity_mps[0], velocity_mps[1]);
  if (steps < 3 || track.size() < steps + 1 || !(speed_mps > 0)) return 0.0;
  // One pass of sums for the normal equations of x(t) = c0 + c1 t + c2 t^2 (t and the positions
  // from the last sample's), and of the squares for the residuals.
  const forecast::TrackSample& last = track.back();
  double st[5] = {0, 0, 0, 0, 0}, sx[3] = {0, 0, 0}, sy[3] = {0, 0, 0}, squares = 0.0;
  for (std::size_t i = track.size() - 1 - steps; i < track.size(); ++i) {
    const double t = static_cast<double>(core::stamp_diff_ns(track[i].stamp_ns, last.stamp_ns)) * 1e-9;
    const double x = track[i].x_m - last.x_m, y = track[i].y_m - last.y_m, t2 = t * t;
    st[0] += 1.0;
    st[1] += t;
    st[2] += t2;
    st[3] += t2 * t;
    st[4] += t2 * t2;
    sx[0] += x;
    sx[1] += x * t;
    sx[2] += x * t2;
    sy[0] += y;
    sy[1] += y * t;
    sy[2] += y * t2;
    squares += x * x + y * y;
  }
  const double d = det3(st[0], st[1], st[2], st[1], st[2], st[3], st[2], st[3], st[4]);
  if (!(std::abs(d) > 1e-12)) return 0.0;
  // Cramer's rule, for x and for y.
  const auto solve = [&](const double* b) {
    return std::array<double, 3>{det3(b[0], st[1], st[2], b[1], st[2], st[3], b[2], st[3], st[4]) / d,
                                 det3(st[0], b[0], st[2], st[1], b[1], st[3], st[2], b[2], st[4]) / d,
                                 det3(st[0], st[1], b[0], st[1], st[2], b[1], st[2], st[3], b[2]) / d};
  };
  const std::array<double, 3> cx = solve(sx), cy = solve(sy);
  // Least squares: the residuals' squares are the positions' less what the fit explains.
  const double residual2 =
      std::max(0.0, squares - (cx[0] * sx[0] + cx[1] * sx[1] + cx[2] * sx[2]) - (cy[0] * sy[0] + cy[1] * sy[1] + cy[2] * sy[2]));
  // The acceleration's variance: 4 var(c2), var(c2) = sigma^2 (N^-1)_33, sigma^2 per coordinate
  // over the 2 (steps + 1 - 3) degrees of freedom of both.
  const double sigma2 = residual2 / (2.0 * static_cast<double>(steps + 1 - 3));
  const double variance = 4.0 * sigma2 * (st[0] * st[2] - st[1] * st[1]) / d;
  const double prior2 = prior_sigma_mps2 * prior_sigma_mps2;
  const double along = 2.0 * (cx[2] * velocity_mps[0] + cy[2] * velocity_mps[1]) / speed_mps;
  return prior2 + variance > 0 ? along * prior2 / (prior2 + variance) : 0.0;
}

}  // namespace roadcast::lanes

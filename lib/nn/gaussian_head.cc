#include "nn/gaussian_head.h"

#include <cmath>
#include <stdexcept>

namespace roadcast::nn {
namespace {

constexpr double kLog2Pi = 1.8378770664093453;

}  // namespace

Gaussian2 gaussian_from_raw(const Eigen::Ref<const Eigen::VectorXd>& raw) {
  return {raw[0], raw[1], std::exp(std::clamp(raw[2], -kLogSigmaLimit, kLogSigmaLimit)),
          std::exp(std::clamp(raw[3], -kLogSigmaLimit, kLogSigmaLimit)), std::clamp(std::tanh(raw[4]), -kRhoLimit, kRhoLimit)};
}

double mahalanobis2(const Gaussian2& g, double x, double y) {
  const double zx = (x - g.mu_x) / g.sigma_x, zy = (y - g.mu_y) / g.sigma_y;
  return (zx * zx + zy * zy - 2.0 * g.rho * zx * zy) / (1.0 - g.rho * g.rho);
}

double gaussian_nll(const Eigen::MatrixXd& raw, const Eigen::MatrixXd& target, Eigen::MatrixXd& draw) {
  if (raw.rows() != 5 || target.rows() != 2 || raw.cols() != target.cols()) {
    throw std::invalid_argument("gaussian_nll: raw must be 5 x B and target 2 x B");
  }
  const Eigen::Index B = raw.cols();
  draw.resize(5, B);
  double total = 0.0;
  for (Eigen::Index k = 0; k < B; ++k) {
    const double ls_x = raw(2, k), ls_y = raw(3, k);
    const double t = std::tanh(raw(4, k));
    const bool clamped = std::abs(t) > kRhoLimit;
    const double rho = std::clamp(t, -kRhoLimit, kRhoLimit);
    const double sx = std::exp(ls_x), sy = std::exp(ls_y);
    const double zx = (target(0, k) - raw(0, k)) / sx, zy = (target(1, k) - raw(1, k)) / sy;
    const double one_m = 1.0 - rho * rho;
    const double q = zx * zx + zy * zy - 2.0 * rho * zx * zy;
    total += kLog2Pi + ls_x + ls_y + 0.5 * std::log(one_m) + q / (2.0 * one_m);
    // d/dzx and d/dzy of q / (2 (1 - rho^2))
    const double dzx = (zx - rho * zy) / one_m, dzy = (zy - rho * zx) / one_m;
    draw(0, k) = -dzx / sx;
    draw(1, k) = -dzy / sy;
    draw(2, k) = 1.0 - dzx * zx;
    draw(3, k) = 1.0 - dzy * zy;
    // d/drho: -rho/(1-rho^2) + [-2 zx zy (1-rho^2) + 2 rho q] / (2 (1-rho^2)^2)
    const double drho = -rho / one_m + (-zx * zy * one_m + rho * q) / (one_m * one_m);
    draw(4, k) = clamped ? 0.0 : drho * (1.0 - t * t);
  }
  draw /= static_cast<double>(B);
  return total / static_cast<double>(B);
}

double mse(const Eigen::MatrixXd& prediction, const Eigen::MatrixXd& target, Eigen::MatrixXd& dprediction) {
  if (prediction.rows() != target.rows() || prediction.cols() != target.cols()) {
    throw std::invalid_argument("mse: shapes differ");
  }
  const Eigen::MatrixXd diff = prediction - target;
  const double n = static_cast<double>(diff.size());
  dprediction = 2.0 * diff / n;
  return diff.squaredNorm() / n;
}

}  // namespace roadcast::nn

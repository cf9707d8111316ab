// The bivariate Gaussian output of stream 1: five raw network outputs per sample mapped to
// (mu_x, mu_y, sigma_x = exp(.), sigma_y = exp(.), rho = tanh(.)), and its negative
// log-likelihood with the gradient with respect to the raw outputs.
//
// NLL = log(2 pi) + log sx + log sy + 0.5 log(1 - rho^2) + (zx^2 + zy^2 - 2 rho zx zy) / (2 (1 - rho^2)),
// z = (target - mu) / sigma. Computed from the raw log-sigmas (no exp then log), with rho kept
// within 1 - 1e-6 of +-1, so it stays finite for any input.
#pragma once

#include <Eigen/Core>

namespace roadcast::nn {

inline constexpr double kRhoLimit = 1.0 - 1e-6;  // |rho| at most this: the NLL stays finite
// A forecast's log sigma (log metres) within this of 0: sigmas from 1 micrometre to 1,000 km. A
// mode that never wins a sample is never trained and its sigma can run off; past these, float
// would make it 0 or infinite, and the mixture's density NaN.
inline constexpr double kLogSigmaLimit = 13.8155;  // log(1e6)

struct Gaussian2 {
  double mu_x, mu_y, sigma_x, sigma_y, rho;
};

// Its log sigmas within kLogSigmaLimit.
Gaussian2 gaussian_from_raw(const Eigen::Ref<const Eigen::VectorXd>& raw);

// The squared Mahalanobis distance of (x, y) from g: 4 or less is inside its 2-sigma ellipse.
double mahalanobis2(const Gaussian2& g, double x, double y);

// raw, target: 5 x batch and 2 x batch. Returns the mean NLL over the batch; draw (5 x batch) gets
// dMeanNLL/draw.
double gaussian_nll(const Eigen::MatrixXd& raw, const Eigen::MatrixXd& target, Eigen::MatrixXd& draw);

// Mean over all entries of (prediction - target)^2; dprediction gets its gradient.
double mse(const Eigen::MatrixXd& prediction, const Eigen::MatrixXd& target, Eigen::MatrixXd& dprediction);

}  // namespace roadcast::nn

// Scores of one method over evaluation windows, in metres against the future positions exactly as
// recorded: ADE, FDE, RMSE per horizon step, NLL, 2-sigma coverage and miss rate.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "eval_report.pb.h"
#include "forecast/trajectory_predictor.h"

namespace roadcast::eval {

class TrajectoryScorer {
 public:
  TrajectoryScorer(int predicted_steps, double miss_threshold_m);
  // One window's forecast (at least predicted_steps steps) against its ground truth (2 x steps).
  void add(const std::vector<forecast::GaussianStep>& forecast, const Eigen::Matrix2Xd& future_m);
  report::MethodScore score(const std::string& method, const std::string& kind) const;
  std::size_t windows() const { return windows_; }

 private:
  int steps_;
  double miss_threshold_m_;
  std::size_t windows_ = 0;
  std::size_t misses_ = 0;
  std::size_t inside_2sigma_ = 0;
  double displacement_sum_m_ = 0.0;
  double final_displacement_sum_m_ = 0.0;
  double nll_sum_ = 0.0;
  std::vector<double> squared_error_sum_m2_;  // per step
};

// -log of the bivariate normal density at (x, y), and its squared Mahalanobis distance.
double gaussian_nll(const forecast::GaussianStep& g, double x_m, double y_m, double* mahalanobis2 = nullptr);

}  // namespace roadcast::eval

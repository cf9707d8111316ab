// Scores of one method over evaluation windows, in metres against the future positions exactly as
// recorded. Of the most likely mode: ADE, FDE, RMSE and 2-sigma coverage per horizon step, miss
// rate. Of the K most likely modes: minADE_K, minFDE_K, their miss rate, INTERACTION's challenge
// miss rate (eval::ChallengeMiss) and Brier-minFDE. Of the whole mixture: NLL.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "eval_report.pb.h"
#include "forecast/trajectory_predictor.h"

namespace roadcast::eval {

class TrajectoryScorer {
 public:
  TrajectoryScorer(int predicted_steps, double step_s, double miss_threshold_m, std::vector<int> top_k = {1, 6});
  // One window's forecast (modes most likely first, each at least predicted_steps steps) against
  // its ground truth (2 x steps), and the truth's final heading and speed where recorded
  // (data::TrajectoryWindow's; NaN where not) for the challenge's miss.
  void add(const std::vector<forecast::TrajectoryMode>& modes, const Eigen::Matrix2Xd& future_m,
           double final_heading_rad = std::numeric_limits<double>::quiet_NaN(),
           double final_speed_mps = std::numeric_limits<double>::quiet_NaN());
  report::MethodScore score(const std::string& method, const std::string& kind) const;
  // Adds another scorer's windows, of the same horizon and K: one place's to the pooled score.
  void merge(const TrajectoryScorer& other);
  std::size_t windows() const { return windows_; }

 private:
  struct TopK {
    int k;
    double ade_sum_m = 0, fde_sum_m = 0, brier_fde_sum_m = 0;
    std::size_t misses = 0;
    std::size_t challenge_misses = 0;
  };

  int steps_;
  double step_s_;
  double miss_threshold_m_;
  std::vector<TopK> top_k_;
  std::size_t windows_ = 0;
  std::size_t misses_ = 0;
  std::size_t modes_ = 0;
  double displacement_sum_m_ = 0.0;
  double final_displacement_sum_m_ = 0.0;
  double nll_sum_ = 0.0;
  std::vector<double> squared_error_sum_m2_;  // per step
  std::vector<std::size_t> inside_2sigma_;    // per step
};

// -log of the bivariate normal density at (x, y), and its squared Mahalanobis distance.
double gaussian_nll(const forecast::GaussianStep& g, double x_m, double y_m, double* mahalanobis2 = nullptr);

// -log sum_k p_k N_k(x, y) over modes at one step, by log-sum-exp (finite however far the point).
double mixture_nll(const std::vector<forecast::TrajectoryMode>& modes, std::size_t step, double x_m, double y_m);

}  // namespace roadcast::eval

#include "eval/trajectory_scorer.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "eval/challenge_miss.h"
#include "nn/gaussian_head.h"

namespace roadcast::eval {

double gaussian_nll(const forecast::GaussianStep& g, double x_m, double y_m, double* mahalanobis2) {
  const double one_minus_rho2 = 1.0 - g.rho * g.rho;
  const double m2 = nn::mahalanobis2({g.mean_x_m, g.mean_y_m, g.sigma_x_m, g.sigma_y_m, g.rho}, x_m, y_m);
  if (mahalanobis2) *mahalanobis2 = m2;
  return std::log(2.0 * M_PI) + std::log(g.sigma_x_m) + std::log(g.sigma_y_m) + 0.5 * std::log(one_minus_rho2) + 0.5 * m2;
}

double mixture_nll(const std::vector<forecast::TrajectoryMode>& modes, std::size_t step, double x_m, double y_m) {
  // log p_k - nll_k per mode, then -log sum exp from the largest term.
  std::vector<double> terms;
  terms.reserve(modes.size());
  for (const forecast::TrajectoryMode& m : modes) {
    if (m.probability > 0) terms.push_back(std::log(m.probability) - gaussian_nll(m.steps[step], x_m, y_m));
  }
  if (terms.empty()) return std::numeric_limits<double>::infinity();
  const double top = *std::max_element(terms.begin(), terms.end());
  double sum = 0;
  for (double t : terms) sum += std::exp(t - top);
  return -(top + std::log(sum));
}

TrajectoryScorer::TrajectoryScorer(int predicted_steps, double step_s, double miss_threshold_m, std::vector<int> top_k)
    : steps_(predicted_steps),
      step_s_(step_s),
      miss_threshold_m_(miss_threshold_m),
      squared_error_sum_m2_(static_cast<std::size_t>(predicted_steps), 0.0),
      inside_2sigma_(static_cast<std::size_t>(predicted_steps), 0) {
  for (int k : top_k) {
    if (k < 1) throw std::invalid_argument("TrajectoryScorer: top-k must be positive");
    top_k_.push_back({k});
  }
}

void TrajectoryScorer::add(const std::vector<forecast::TrajectoryMode>& modes, const Eigen::Matrix2Xd& future_m, double final_heading_rad,
                           double final_speed_mps) {
  if (modes.empty() || future_m.cols() != steps_)
    throw std::invalid_argument("TrajectoryScorer: no modes, or ground truth not of the horizon");
  for (const forecast::TrajectoryMode& m : modes) {
    if (static_cast<int>(m.steps.size()) < steps_) throw std::invalid_argument("TrajectoryScorer: a mode shorter than the horizon");
  }
  ++windows_;
  modes_ = std::max(modes_, modes.size());
  // Per mode: its ADE and FDE against the truth; per step, the most likely mode's squared error.
  std::vector<double> ade_m(modes.size(), 0.0), fde_m(modes.size(), 0.0);
  std::vector<bool> challenge_miss(modes.size(), false);
  const ChallengeMiss challenge(future_m, step_s_, final_heading_rad, final_speed_mps);
  for (std::size_t k = 0; k < modes.size(); ++k) {
    for (int s = 0; s < steps_; ++s) {
      const forecast::GaussianStep g = modes[k].steps[static_cast<std::size_t>(s)];
      const double e = std::hypot(g.mean_x_m - future_m(0, s), g.mean_y_m - future_m(1, s));
      if (k == 0) squared_error_sum_m2_[static_cast<std::size_t>(s)] += e * e;
      ade_m[k] += e / steps_;
      if (s == steps_ - 1) {
        fde_m[k] = e;
        challenge_miss[k] = challenge.misses({g.mean_x_m - future_m(0, s), g.mean_y_m - future_m(1, s)});
      }
    }
  }
  const forecast::TrajectoryMode& best = modes.front();
  for (int s = 0; s < steps_; ++s) {
    const auto u = static_cast<std::size_t>(s);
    const forecast::GaussianStep g = best.steps[u];
    if (nn::mahalanobis2({g.mean_x_m, g.mean_y_m, g.sigma_x_m, g.sigma_y_m, g.rho}, future_m(0, s), future_m(1, s)) <= 4.0)
      ++inside_2sigma_[u];
    nll_sum_ += mixture_nll(modes, u, future_m(0, s), future_m(1, s));
  }
  displacement_sum_m_ += ade_m.front() * steps_;
  final_displacement_sum_m_ += fde_m.front();
  if (fde_m.front() > miss_threshold_m_) ++misses_;
  for (TopK& t : top_k_) {
    const std::size_t n = std::min(modes.size(), static_cast<std::size_t>(t.k));
    const std::size_t k =
        static_cast<std::size_t>(std::min_element(fde_m.begin(), fde_m.begin() + static_cast<std::ptrdiff_t>(n)) - fde_m.begin());
    t.ade_sum_m += ade_m[k];
    t.fde_sum_m += fde_m[k];
    t.brier_fde_sum_m += fde_m[k] + (1.0 - modes[k].probability) * (1.0 - modes[k].probability);
    if (fde_m[k] > miss_threshold_m_) ++t.misses;
    if (std::all_of(challenge_miss.begin(), challenge_miss.begin() + static_cast<std::ptrdiff_t>(n), [](bool m) { return m; }))
      ++t.challenge_misses;
  }
}

void TrajectoryScorer::merge(const TrajectoryScorer& other) {
  if (other.steps_ != steps_ || other.top_k_.size() != top_k_.size())
    throw std::invalid_argument("TrajectoryScorer: merging scores of another horizon or K");
  windows_ += other.windows_;
  misses_ += other.misses_;
  modes_ = std::max(modes_, other.modes_);
  displacement_sum_m_ += other.displacement_sum_m_;
  final_displacement_sum_m_ += other.final_displacement_sum_m_;
  nll_sum_ += other.nll_sum_;
  for (std::size_t s = 0; s < squared_error_sum_m2_.size(); ++s) {
    squared_error_sum_m2_[s] += other.squared_error_sum_m2_[s];
    inside_2sigma_[s] += other.inside_2sigma_[s];
  }
  for (std::size_t i = 0; i < top_k_.size(); ++i) {
    TopK& t = top_k_[i];
    const TopK& o = other.top_k_[i];
    if (o.k != t.k) throw std::invalid_argument("TrajectoryScorer: merging scores of another K");
    t.ade_sum_m += o.ade_sum_m;
    t.fde_sum_m += o.fde_sum_m;
    t.brier_fde_sum_m += o.brier_fde_sum_m;
    t.misses += o.misses;
    t.challenge_misses += o.challenge_misses;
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
  std::size_t inside = 0;
  for (std::size_t c : inside_2sigma_) {
    inside += c;
    m.add_coverage_2sigma_per_step(static_cast<double>(c) / n);
  }
  m.set_coverage_2sigma(static_cast<double>(inside) / points);
  m.set_miss_rate(static_cast<double>(misses_) / n);
  m.set_modes(static_cast<std::uint32_t>(modes_));
  for (const TopK& t : top_k_) {
    report::TopKScore& s = *m.add_top_k();
    s.set_k(static_cast<std::uint32_t>(t.k));
    s.set_min_ade_m(t.ade_sum_m / n);
    s.set_min_fde_m(t.fde_sum_m / n);
    s.set_miss_rate(static_cast<double>(t.misses) / n);
    s.set_challenge_miss_rate(static_cast<double>(t.challenge_misses) / n);
    s.set_brier_min_fde_m(t.brier_fde_sum_m / n);
  }
  return m;
}

}  // namespace roadcast::eval

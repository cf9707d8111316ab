#include "cluster/kmeans.h"

#include <algorithm>
#include <limits>
#include <random>
#include <set>
#include <vector>

namespace roadcast::cluster {
namespace {

int distinct_rows(const Eigen::MatrixXd& p) {
  std::set<std::vector<double>> seen;
  for (Eigen::Index i = 0; i < p.rows(); ++i) {
    std::vector<double> row(static_cast<std::size_t>(p.cols()));
    for (Eigen::Index j = 0; j < p.cols(); ++j) row[static_cast<std::size_t>(j)] = p(i, j);
    seen.insert(std::move(row));
  }
  return static_cast<int>(seen.size());
}

Eigen::MatrixXd seed_plus_plus(const Eigen::MatrixXd& p, int k, std::mt19937_64& rng) {
  const Eigen::Index n = p.rows();
  Eigen::MatrixXd centres(k, p.cols());
  centres.row(0) = p.row(std::uniform_int_distribution<Eigen::Index>(0, n - 1)(rng));
  Eigen::VectorXd d2 = (p.rowwise() - centres.row(0)).rowwise().squaredNorm();
  for (int c = 1; c < k; ++c) {
    // Sample proportionally to the squared distance to the nearest centre chosen so far.
    std::discrete_distribution<Eigen::Index> pick(d2.data(), d2.data() + n);
    centres.row(c) = p.row(pick(rng));
    d2 = d2.cwiseMin((p.rowwise() - centres.row(c)).rowwise().squaredNorm());
  }
  return centres;
}

KMeansResult lloyd(const Eigen::MatrixXd& p, Eigen::MatrixXd centres, int max_iterations) {
  const Eigen::Index n = p.rows();
  const int k = static_cast<int>(centres.rows());
  KMeansResult r;
  r.labels.assign(static_cast<std::size_t>(n), -1);
  for (r.iterations = 1; r.iterations <= max_iterations; ++r.iterations) {
    bool changed = false;
    r.inertia = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      Eigen::Index best = 0;
      const double d = (centres.rowwise() - p.row(i)).rowwise().squaredNorm().minCoeff(&best);
      r.inertia += d;
      if (r.labels[i] != best) {
        r.labels[i] = static_cast<int>(best);
        changed = true;
      }
    }
    if (!changed) break;
    Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(k, p.cols());
    Eigen::VectorXd counts = Eigen::VectorXd::Zero(k);
    for (Eigen::Index i = 0; i < n; ++i) {
      sums.row(r.labels[i]) += p.row(i);
      counts[r.labels[i]] += 1;
    }
    for (int c = 0; c < k; ++c) {
      if (counts[c] > 0) centres.row(c) = sums.row(c) / counts[c];  // an empty cluster keeps its centre
    }
  }
  r.iterations = std::min(r.iterations, max_iterations);
  r.centres = std::move(centres);
  return r;
}

}  // namespace

KMeansResult kmeans(const Eigen::MatrixXd& points, int k, const KMeansOptions& options) {
  if (points.rows() == 0 || k <= 0) return {};
  k = std::min(k, distinct_rows(points));
  std::mt19937_64 rng(options.seed);
  KMeansResult best;
  best.inertia = std::numeric_limits<double>::infinity();
  for (int run = 0; run < std::max(options.restarts, 1); ++run) {
    KMeansResult r = lloyd(points, seed_plus_plus(points, k, rng), options.max_iterations);
    if (r.inertia < best.inertia) best = std::move(r);
  }
  return best;
}

KMeansResult kmeans(const Eigen::VectorXd& values, int k, const KMeansOptions& options) {
  return kmeans(Eigen::MatrixXd(values), k, options);
}

}  // namespace roadcast::cluster

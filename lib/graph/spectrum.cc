#include "graph/spectrum.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

#include <Eigen/QR>

#include "graph/component_eigensolver.h"

namespace roadcast::graph {
namespace {

constexpr double kTieTolerance = 1e-9;

// Index of the largest row norm; rows within kTieTolerance of the largest go to the lowest index
// (the smallest agent id, rows being in id order).
Eigen::Index pivot_row(const Eigen::MatrixXd& basis) {
  const Eigen::VectorXd norms = basis.rowwise().norm();
  const double best = norms.maxCoeff();
  for (Eigen::Index r = 0; r < norms.size(); ++r) {
    if (norms[r] >= best - kTieTolerance * std::max(best, 1.0)) return r;
  }
  return 0;
}

std::vector<int> degenerate_groups(const Eigen::VectorXd& values, double tolerance) {
  std::vector<int> starts{0};
  for (Eigen::Index i = 1; i < values.size(); ++i) {
    // Eigenpair 0 (the constant vector) always stands alone: it is fixed exactly.
    if (i == 1 || values[i] - values[i - 1] > tolerance) starts.push_back(static_cast<int>(i));
  }
  if (values.size() > 0) starts.push_back(static_cast<int>(values.size()));
  return starts;
}

ComponentSpectrum solve_component(const Eigen::SparseMatrix<double>& laplacian, std::vector<int> rows,
                                  const config::SpectrumConfig& config) {
  const int n = static_cast<int>(rows.size());
  const int m = std::min(config.k(), n);
  ComponentSpectrum c;
  c.rows = std::move(rows);
  if (n == 1) {
    c.eigenvalues = Eigen::VectorXd::Zero(1);
    c.eigenvectors = Eigen::MatrixXd::Ones(1, 1);
    c.group_starts = {0, 1};
    return c;
  }
  EigenPairs pairs;
  if (n <= config.dense_max_agents() || m >= n) {
    pairs = smallest_eigenpairs_dense(laplacian, m);
  } else {
    try {
      pairs = smallest_eigenpairs_sparse(laplacian, m);
    } catch (const std::runtime_error&) {
      // Lanczos did not converge (near-degenerate spectrum): the dense solve always does, slower.
      pairs = smallest_eigenpairs_dense(laplacian, m);
    }
  }
  c.eigenvalues = std::move(pairs.values);
  c.eigenvectors = std::move(pairs.vectors);
  c.eigenvalues[0] = 0.0;
  c.eigenvectors.col(0).setConstant(1.0 / std::sqrt(static_cast<double>(n)));
  // Spectral scale: Gershgorin bound on the largest eigenvalue (twice the largest degree).
  const double scale = std::max(2.0 * laplacian.diagonal().maxCoeff(), 1e-300);
  c.group_starts = degenerate_groups(c.eigenvalues, config.degenerate_tolerance() * scale);
  for (std::size_t g = 1; g + 1 < c.group_starts.size(); ++g) {
    const int start = c.group_starts[g], width = c.group_starts[g + 1] - start;
    c.eigenvectors.middleCols(start, width) = canonical_subspace_basis(c.eigenvectors.middleCols(start, width));
  }
  return c;
}

}  // namespace

Eigen::MatrixXd canonical_subspace_basis(const Eigen::MatrixXd& basis) {
  Eigen::MatrixXd remaining = basis;
  Eigen::MatrixXd out(basis.rows(), basis.cols());
  for (Eigen::Index col = 0; col < basis.cols(); ++col) {
    const Eigen::Index r = pivot_row(remaining);
    const Eigen::VectorXd c = remaining.row(r).transpose().normalized();  // coefficients in `remaining`
    out.col(col) = remaining * c;                                         // projection of agent r's unit vector, normalized: entry r > 0
    if (remaining.cols() == 1) break;
    // An orthonormal basis of c's complement: the last columns of a Householder Q of c.
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(c);
    const Eigen::MatrixXd q = qr.householderQ();
    remaining = remaining * q.rightCols(q.cols() - 1);
  }
  return out;
}

Eigen::VectorXd ComponentSpectrum::fiedler_vector() const {
  return eigenvectors.cols() > 1 ? Eigen::VectorXd(eigenvectors.col(1)) : Eigen::VectorXd();
}

Eigen::MatrixXd Spectrum::agent_embedding(int n) const {
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(n, k);
  for (const ComponentSpectrum& c : components) {
    for (std::size_t r = 0; r < c.rows.size(); ++r) {
      out.row(c.rows[r]).head(c.eigenvectors.cols()) = c.eigenvectors.row(static_cast<Eigen::Index>(r));
    }
  }
  return out;
}

Eigen::MatrixXd Spectrum::agent_eigenvalues(int n) const {
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(n, k);
  for (const ComponentSpectrum& c : components) {
    for (const int row : c.rows) out.row(row).head(c.eigenvalues.size()) = c.eigenvalues.transpose();
  }
  return out;
}

Spectrum::Global Spectrum::smallest(int n) const {
  std::vector<std::tuple<double, int, int>> pairs;  // (value, component, index)
  for (std::size_t ci = 0; ci < components.size(); ++ci) {
    for (Eigen::Index i = 0; i < components[ci].eigenvalues.size(); ++i) {
      pairs.emplace_back(components[ci].eigenvalues[i], static_cast<int>(ci), static_cast<int>(i));
    }
  }
  const auto take = std::min<std::size_t>(static_cast<std::size_t>(k), pairs.size());
  std::partial_sort(pairs.begin(), pairs.begin() + take, pairs.end());
  Global g{Eigen::VectorXd(take), Eigen::MatrixXd::Zero(n, take)};
  for (std::size_t p = 0; p < take; ++p) {
    const auto [value, ci, index] = pairs[p];
    g.values[p] = value;
    const ComponentSpectrum& c = components[ci];
    for (std::size_t r = 0; r < c.rows.size(); ++r) g.vectors(c.rows[r], p) = c.eigenvectors(r, index);
  }
  return g;
}

Spectrum compute_spectrum(const TrafficGraph& graph, const config::SpectrumConfig& config) {
  if (config.k() < 1) throw std::invalid_argument("spectrum k must be at least 1");
  Spectrum s;
  s.k = config.k();
  const std::vector<Eigen::SparseMatrix<double>> laplacians = graph.component_laplacians();
  s.components.reserve(graph.components.size());
  for (std::size_t c = 0; c < graph.components.size(); ++c) {
    s.components.push_back(solve_component(laplacians[c], graph.components[c], config));
  }
  return s;
}

}  // namespace roadcast::graph

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "graph/component_eigensolver.h"
#include "graph/spectrum.h"
#include "graph/spectrum_aligner.h"
#include "graph/traffic_graph.h"

namespace roadcast::graph {
namespace {

struct Scene2D {
  std::vector<core::AgentId> ids;
  std::vector<Eigen::Vector2d> p;
};

// Several lanes of traffic with random spacing: many components of assorted sizes.
Scene2D traffic(int n, std::uint64_t seed, double spacing_m = 8.0) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> gap(0.5 * spacing_m, 1.5 * spacing_m);
  Scene2D s;
  double x[3] = {0, 0, 0};
  for (int i = 0; i < n; ++i) {
    const int lane = i % 3;
    x[lane] += gap(rng);
    s.ids.push_back(static_cast<core::AgentId>(1000 + 7 * i));
    s.p.emplace_back(x[lane], 3.5 * lane);
  }
  return s;
}

config::SpectrumConfig spectrum_config(int k = 4) {
  config::SpectrumConfig c;
  c.set_k(k);
  return c;
}

std::map<core::AgentId, Eigen::VectorXd> embedding_by_id(const TrafficGraph& g, const Spectrum& s) {
  const Eigen::MatrixXd e = s.agent_embedding(g.size());
  std::map<core::AgentId, Eigen::VectorXd> out;
  for (int i = 0; i < g.size(); ++i) out[g.ids[i]] = e.row(i).transpose();
  return out;
}

TEST(Spectrum, TwoAgentsHandComputed) {
  config::GraphConfig gc;
  const TrafficGraph g = build_traffic_graph({5, 3}, {{0, 0}, {2, 0}}, gc).value();
  const Spectrum s = compute_spectrum(g, spectrum_config(4));
  ASSERT_EQ(s.components.size(), 1u);
  const ComponentSpectrum& c = s.components[0];
  ASSERT_EQ(c.eigenvalues.size(), 2);
  EXPECT_DOUBLE_EQ(c.eigenvalues[0], 0.0);
  EXPECT_NEAR(c.eigenvalues[1], 2 * std::exp(-2.0), 1e-15);
  EXPECT_NEAR(c.algebraic_connectivity(), 2 * std::exp(-2.0), 1e-15);
  // Rows are in id order (id 3 = row 1 first). Equal magnitudes: the smallest id is positive.
  EXPECT_EQ(c.rows, (std::vector<int>{1, 0}));
  const Eigen::VectorXd f = c.fiedler_vector();
  EXPECT_NEAR(f[0], 1 / std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(f[1], -1 / std::sqrt(2.0), 1e-12);
  const Eigen::MatrixXd e = s.agent_embedding(2);
  EXPECT_NEAR(e(1, 1), 1 / std::sqrt(2.0), 1e-12) << "agent id 3";
  EXPECT_EQ(e(0, 2), 0.0) << "zero-padded beyond the component's size";
}

TEST(Spectrum, EigenpairsAreEigenpairsAndOrthonormal) {
  const Scene2D t = traffic(240, 3);
  config::GraphConfig gc;
  const TrafficGraph g = build_traffic_graph(t.ids, t.p, gc).value();
  const auto laplacians = g.component_laplacians();
  const Spectrum s = compute_spectrum(g, spectrum_config(5));
  for (std::size_t c = 0; c < s.components.size(); ++c) {
    const ComponentSpectrum& cs = s.components[c];
    const Eigen::MatrixXd L = Eigen::MatrixXd(laplacians[c]);
    const Eigen::MatrixXd& U = cs.eigenvectors;
    EXPECT_LT((U.transpose() * U - Eigen::MatrixXd::Identity(U.cols(), U.cols())).norm(), 1e-9);
    EXPECT_LT((L * U - U * cs.eigenvalues.asDiagonal()).norm(), 1e-9);
    for (Eigen::Index i = 1; i < cs.eigenvalues.size(); ++i) EXPECT_LE(cs.eigenvalues[i - 1], cs.eigenvalues[i]);
  }
}

TEST(Spectrum, GlobalZeroEigenvaluesCountComponents) {
  const Scene2D t = traffic(90, 5, 12.0);
  config::GraphConfig gc;
  const TrafficGraph g = build_traffic_graph(t.ids, t.p, gc).value();
  const int k = static_cast<int>(g.components.size()) + 5;
  const Spectrum s = compute_spectrum(g, spectrum_config(k));
  const Spectrum::Global global = s.smallest(g.size());
  ASSERT_EQ(global.values.size(), k);
  EXPECT_EQ((global.values.array() == 0.0).count(), static_cast<long>(g.components.size()));
  const Eigen::MatrixXd gram = global.vectors.transpose() * global.vectors;
  EXPECT_LT((gram - Eigen::MatrixXd::Identity(k, k)).norm(), 1e-9);
  // Against a dense solve of the whole L.
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(g.laplacian()));
  EXPECT_LT((global.values - es.eigenvalues().head(k)).cwiseAbs().maxCoeff(), 1e-10);
}

TEST(Spectrum, SparseAndDenseSolversAgree) {
  // One long component (spacing below mu): Spectra's shift-invert against Eigen's dense solve.
  const Scene2D t = traffic(300, 11, 4.0);
  config::GraphConfig gc;
  const TrafficGraph g = build_traffic_graph(t.ids, t.p, gc).value();
  ASSERT_EQ(g.components.size(), 1u);
  const auto L = g.component_laplacians()[0];
  const EigenPairs dense = smallest_eigenpairs_dense(L, 6);
  const EigenPairs sparse = smallest_eigenpairs_sparse(L, 6);
  EXPECT_LT((dense.values - sparse.values).cwiseAbs().maxCoeff(), 1e-10);
  for (int k = 1; k < 6; ++k) {
    EXPECT_NEAR(std::abs(dense.vectors.col(k).dot(sparse.vectors.col(k))), 1.0, 1e-6) << "eigenvector " << k;
  }
  config::SpectrumConfig via_sparse = spectrum_config(6), via_dense = spectrum_config(6);
  via_sparse.set_dense_max_agents(10);
  via_dense.set_dense_max_agents(1000);
  const auto a = embedding_by_id(g, compute_spectrum(g, via_sparse));
  const auto b = embedding_by_id(g, compute_spectrum(g, via_dense));
  double worst = 0;
  for (const auto& [id, row] : a) worst = std::max(worst, (row - b.at(id)).cwiseAbs().maxCoeff());
  EXPECT_LT(worst, 1e-6) << "the canonical convention removes the solvers' sign differences";
}

TEST(Spectrum, CanonicalUnderAnyPermutationOfTheAgents) {
  const Scene2D t = traffic(120, 17);
  config::GraphConfig gc;
  const TrafficGraph g = build_traffic_graph(t.ids, t.p, gc).value();
  const auto reference = embedding_by_id(g, compute_spectrum(g, spectrum_config(4)));
  std::mt19937_64 rng(99);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<int> order(t.ids.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), rng);
    Scene2D permuted;
    for (const int i : order) {
      permuted.ids.push_back(t.ids[i]);
      permuted.p.push_back(t.p[i]);
    }
    const TrafficGraph pg = build_traffic_graph(permuted.ids, permuted.p, gc).value();
    const auto got = embedding_by_id(pg, compute_spectrum(pg, spectrum_config(4)));
    for (const auto& [id, row] : reference) EXPECT_LT((row - got.at(id)).cwiseAbs().maxCoeff(), 1e-9) << "agent " << id;
  }
}

TEST(Spectrum, RepeatedEigenvalueGetsACanonicalBasis) {
  // A star: a centre with three leaves 9 m away (and 15.6 m from each other). Eigenvalue w repeats.
  config::GraphConfig gc;
  const double r = 9.0;
  const std::vector<Eigen::Vector2d> p = {{0, 0}, {r, 0}, {-r / 2, r * std::sqrt(3.0) / 2}, {-r / 2, -r * std::sqrt(3.0) / 2}};
  const TrafficGraph g = build_traffic_graph({1, 2, 3, 4}, p, gc).value();
  const Spectrum s = compute_spectrum(g, spectrum_config(4));
  const ComponentSpectrum& c = s.components[0];
  const double w = std::exp(-r);
  EXPECT_NEAR(c.eigenvalues[1], w, 1e-12);
  EXPECT_NEAR(c.eigenvalues[2], w, 1e-12);
  EXPECT_NEAR(c.eigenvalues[3], 4 * w, 1e-12);
  EXPECT_EQ(c.group_starts, (std::vector<int>{0, 1, 3, 4}));
  // Same star, rows listed in another order and the leaves relabelled among themselves by
  // position: the basis is a function of ids only.
  const TrafficGraph g2 = build_traffic_graph({3, 1, 4, 2}, {p[2], p[0], p[3], p[1]}, gc).value();
  const auto a = embedding_by_id(g, s);
  const auto b = embedding_by_id(g2, compute_spectrum(g2, spectrum_config(4)));
  for (const auto& [id, row] : a) EXPECT_LT((row - b.at(id)).cwiseAbs().maxCoeff(), 1e-9);
  // The canonical basis spans the same subspace and is orthonormal.
  const Eigen::MatrixXd q = c.eigenvectors.middleCols(1, 2);
  EXPECT_LT((q.transpose() * q - Eigen::Matrix2d::Identity()).norm(), 1e-12);
}

TEST(CanonicalSubspaceBasis, IndependentOfTheInputRotation) {
  std::mt19937_64 rng(4);
  std::normal_distribution<double> n01;
  Eigen::MatrixXd m(8, 3);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = n01(rng);
  const Eigen::MatrixXd q = Eigen::HouseholderQR<Eigen::MatrixXd>(m).householderQ() * Eigen::MatrixXd::Identity(8, 3);
  Eigen::Matrix3d r0;
  for (Eigen::Index i = 0; i < 9; ++i) r0.data()[i] = n01(rng);
  const Eigen::Matrix3d rotation = Eigen::HouseholderQR<Eigen::Matrix3d>(r0).householderQ();
  const Eigen::MatrixXd a = canonical_subspace_basis(q);
  const Eigen::MatrixXd b = canonical_subspace_basis(q * rotation);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((a.transpose() * a - Eigen::Matrix3d::Identity()).norm(), 1e-12);
}

TEST(SpectrumAligner, UndoesSignFlipsAgainstThePreviousFrame) {
  const Scene2D t = traffic(60, 23);
  config::GraphConfig gc;
  const TrafficGraph g = build_traffic_graph(t.ids, t.p, gc).value();
  SpectrumAligner aligner;
  Spectrum first = compute_spectrum(g, spectrum_config(4));
  aligner.align(g, first);
  // The same graph again, as a solver might return it: every non-constant vector flipped.
  Spectrum flipped = first;
  for (auto& c : flipped.components) {
    if (c.eigenvectors.cols() > 1) c.eigenvectors.rightCols(c.eigenvectors.cols() - 1) *= -1.0;
  }
  aligner.align(g, flipped);
  EXPECT_LT((flipped.agent_embedding(g.size()) - first.agent_embedding(g.size())).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(SpectrumAligner, KeepsCoordinatesSmoothAsTrafficMoves) {
  // Agents drift a little each frame; aligned coordinates must not jump (no sign flips).
  Scene2D t = traffic(45, 31, 5.0);
  config::GraphConfig gc;
  SpectrumAligner aligner;
  std::map<core::AgentId, Eigen::VectorXd> previous;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> jitter(0.0, 0.02);
  double worst = 0;
  for (int frame = 0; frame < 30; ++frame) {
    for (auto& p : t.p) p += Eigen::Vector2d(1.0 + jitter(rng), jitter(rng));
    const TrafficGraph g = build_traffic_graph(t.ids, t.p, gc).value();
    Spectrum s = compute_spectrum(g, spectrum_config(3));
    aligner.align(g, s);
    const auto now = embedding_by_id(g, s);
    if (!previous.empty()) {
      for (const auto& [id, row] : now) worst = std::max(worst, (row - previous.at(id)).cwiseAbs().maxCoeff());
    }
    previous = now;
  }
  EXPECT_LT(worst, 0.2);
}

TEST(Spectrum, RejectsNonPositiveK) {
  config::GraphConfig gc;
  const TrafficGraph g = build_traffic_graph({1}, {{0, 0}}, gc).value();
  EXPECT_THROW(compute_spectrum(g, spectrum_config(0)), std::invalid_argument);
}

}  // namespace
}  // namespace roadcast::graph

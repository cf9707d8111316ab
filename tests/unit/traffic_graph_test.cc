#include <cmath>
#include <random>
#include <set>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "core/neighbour_grid.h"
#include "graph/traffic_graph.h"

namespace roadcast::graph {
namespace {

TrafficGraph graph_of(const std::vector<Eigen::Vector2d>& p, double mu = 10.0) {
  std::vector<core::AgentId> ids;
  for (std::size_t i = 0; i < p.size(); ++i) ids.push_back(100 + i);
  config::GraphConfig c;
  c.set_mu_m(mu);
  return build_traffic_graph(ids, p, c).value();
}

std::vector<Eigen::Vector2d> random_points(int n, double extent_m, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0, extent_m);
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < n; ++i) p.emplace_back(u(rng), u(rng) * 0.2);
  return p;
}

// Three agents at 3, 4 and 5 m from each other, and a fourth one far away.
TEST(TrafficGraph, HandComputedTriangle) {
  const TrafficGraph g = graph_of({{0, 0}, {3, 0}, {3, 4}, {50, 50}});
  const double a = std::exp(-3.0), b = std::exp(-4.0), c = std::exp(-5.0);  // d01, d12, d02
  const Eigen::MatrixXd A = Eigen::MatrixXd(g.adjacency());
  Eigen::MatrixXd expected_a = Eigen::MatrixXd::Zero(4, 4);
  expected_a(0, 1) = expected_a(1, 0) = a;
  expected_a(1, 2) = expected_a(2, 1) = b;
  expected_a(0, 2) = expected_a(2, 0) = c;
  EXPECT_LT((A - expected_a).norm(), 1e-15);
  const Eigen::MatrixXd L = Eigen::MatrixXd(g.laplacian());
  Eigen::MatrixXd expected_l = -expected_a;
  expected_l(0, 0) = a + c;
  expected_l(1, 1) = a + b;
  expected_l(2, 2) = b + c;
  EXPECT_LT((L - expected_l).norm(), 1e-15);
  // A weighted triangle's Laplacian has eigenvalues 0 and the roots of
  // x^2 - 2(a+b+c) x + 3(ab+bc+ca).
  const double s = a + b + c, q = a * b + b * c + c * a;
  const double disc = std::sqrt(s * s - 3 * q);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(L.topLeftCorner(3, 3));
  EXPECT_NEAR(es.eigenvalues()[0], 0.0, 1e-15);
  EXPECT_NEAR(es.eigenvalues()[1], s - disc, 1e-15);
  EXPECT_NEAR(es.eigenvalues()[2], s + disc, 1e-15);
  ASSERT_EQ(g.components.size(), 2u);
  EXPECT_EQ(g.components[0], (std::vector<int>{0, 1, 2}));
  EXPECT_EQ(g.components[1], (std::vector<int>{3}));
}

TEST(TrafficGraph, EdgesOnlyStrictlyInsideMu) {
  const TrafficGraph g = graph_of({{0, 0}, {10, 0}, {19.999, 0}});
  ASSERT_EQ(g.edges.size(), 1u);
  EXPECT_EQ(g.edges[0].i, 1);
  EXPECT_EQ(g.edges[0].j, 2);
  EXPECT_EQ(g.components.size(), 2u);
}

TEST(TrafficGraph, LaplacianPropertiesOnRandomTraffic) {
  for (const std::uint64_t seed : {1, 2, 3}) {
    const TrafficGraph g = graph_of(random_points(150, 300, seed));
    const Eigen::MatrixXd L = Eigen::MatrixXd(g.laplacian());
    EXPECT_LT((L - L.transpose()).norm(), 1e-14);
    EXPECT_LT(L.rowwise().sum().cwiseAbs().maxCoeff(), 1e-14);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(L);
    EXPECT_GT(es.eigenvalues().minCoeff(), -1e-12) << "positive semi-definite";
    const double tol = 1e-10;
    const auto zeros = (es.eigenvalues().array().abs() < tol).count();
    EXPECT_EQ(zeros, static_cast<long>(g.components.size())) << "multiplicity of 0 = component count";
  }
}

TEST(NeighbourGrid, FindsExactlyThePairsOfABruteForceSearch) {
  const auto p = random_points(400, 200, 7);
  std::set<std::pair<int, int>> grid_pairs, brute;
  core::NeighbourGrid grid(p, 10.0);
  grid.for_each_pair_within(10.0, [&](int i, int j, double d) {
    EXPECT_LT(i, j);
    EXPECT_NEAR(d, (p[i] - p[j]).norm(), 1e-12);
    EXPECT_TRUE(grid_pairs.insert({i, j}).second) << "pair reported twice";
    return true;
  });
  for (int i = 0; i < static_cast<int>(p.size()); ++i) {
    for (int j = i + 1; j < static_cast<int>(p.size()); ++j) {
      if ((p[i] - p[j]).norm() < 10.0) brute.insert({i, j});
    }
  }
  EXPECT_FALSE(brute.empty());
  EXPECT_EQ(grid_pairs, brute);
}

TEST(NeighbourGrid, NegativeCoordinatesAndCellBorders) {
  const std::vector<Eigen::Vector2d> p = {{-0.5, -0.5}, {0.5, 0.5}, {-10.2, 0}, {-19.9, 0}};
  std::set<std::pair<int, int>> pairs;
  core::NeighbourGrid(p, 10.0).for_each_pair_within(10.0, [&](int i, int j, double) { return pairs.insert({i, j}).second; });
  EXPECT_EQ(pairs, (std::set<std::pair<int, int>>{{0, 1}, {0, 2}, {2, 3}}));
}

TEST(TrafficGraph, ComponentsFollowIdsNotRowOrder) {
  config::GraphConfig c;
  const TrafficGraph g = build_traffic_graph({30, 10, 20}, {{100, 0}, {0, 0}, {3, 0}}, c).value();
  ASSERT_EQ(g.components.size(), 2u);
  EXPECT_EQ(g.components[0], (std::vector<int>{1, 2})) << "component with id 10 first, rows in id order";
  EXPECT_EQ(g.components[1], (std::vector<int>{0}));
  EXPECT_EQ(g.component_of[0], 1);
}

// Too many edges is the frame's refusal (the service counts it as too_many_edges), not a fault.
TEST(TrafficGraph, AFrameOverTheEdgeLimitGivesItsReasonInsteadOfAGraph) {
  config::GraphConfig c;
  c.set_max_edges(2);
  const auto over = build_traffic_graph({1, 2, 3}, {{0, 0}, {1, 0}, {2, 0}}, c);  // three pairs within mu_m
  ASSERT_FALSE(over);
  EXPECT_NE(over.error().find("limit 2 (GraphConfig.max_edges)"), std::string::npos) << over.error();
  c.set_max_edges(3);
  const auto within = build_traffic_graph({1, 2, 3}, {{0, 0}, {1, 0}, {2, 0}}, c);
  ASSERT_TRUE(within);
  EXPECT_EQ(within->edges.size(), 3u);
}

TEST(TrafficGraph, RejectsMismatchedInput) {
  config::GraphConfig c;
  EXPECT_THROW(build_traffic_graph({1, 2}, {{0, 0}}, c), std::invalid_argument);
  c.set_mu_m(0);
  EXPECT_THROW(build_traffic_graph({1}, {{0, 0}}, c), std::invalid_argument);
}

}  // namespace
}  // namespace roadcast::graph

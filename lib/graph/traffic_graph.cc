#include "graph/traffic_graph.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

#include "core/neighbour_grid.h"

namespace roadcast::graph {
namespace {

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) i = parent[i] = parent[parent[i]];
  return i;
}

void label_components(TrafficGraph& g) {
  const int n = g.size();
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  for (const Edge& e : g.edges) {
    const int a = find_root(parent, e.i), b = find_root(parent, e.j);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  // Rows sorted by id; the first row met of each root starts a component, so components come out
  // ordered by smallest id and list their rows in id order.
  std::vector<int> by_id(n);
  std::iota(by_id.begin(), by_id.end(), 0);
  std::sort(by_id.begin(), by_id.end(), [&](int a, int b) { return g.ids[a] < g.ids[b]; });
  std::vector<int> component_of_root(n, -1);
  g.component_of.assign(n, -1);
  g.components.clear();
  for (const int row : by_id) {
    const int root = find_root(parent, row);
    if (component_of_root[root] < 0) {
      component_of_root[root] = static_cast<int>(g.components.size());
      g.components.emplace_back();
    }
    g.component_of[row] = component_of_root[root];
    g.components[component_of_root[root]].push_back(row);
  }
}

}  // namespace

core::Expected<TrafficGraph> build_traffic_graph(std::vector<core::AgentId> ids, std::vector<Eigen::Vector2d> positions_m,
                                                 const config::GraphConfig& config) {
  if (ids.size() != positions_m.size()) throw std::invalid_argument("build_traffic_graph: ids and positions differ in size");
  if (!(config.mu_m() > 0)) throw std::invalid_argument("build_traffic_graph: mu_m must be positive");
  TrafficGraph g;
  g.ids = std::move(ids);
  g.positions_m = std::move(positions_m);
  g.mu_m = config.mu_m();
  g.degree = Eigen::VectorXd::Zero(g.size());
  core::NeighbourGrid grid(g.positions_m, g.mu_m);
  const std::size_t max_edges = config.max_edges();
  auto too_many = [&](const std::string& found) {
    return core::Unexpected{found + " edges among " + std::to_string(g.size()) + " agents within " + std::to_string(g.mu_m) + " m, limit " +
                            std::to_string(max_edges) + " (GraphConfig.max_edges)"};
  };
  if (const std::size_t at_least = grid.min_pairs_within_cell(); at_least > max_edges) {
    return too_many("at least " + std::to_string(at_least));
  }
  const bool within_limit = grid.for_each_pair_within(g.mu_m, [&](int i, int j, double d) {
    if (g.edges.size() >= max_edges) return false;
    const double w = std::exp(-d);
    g.edges.push_back({i, j, d, w});
    g.degree[i] += w;
    g.degree[j] += w;
    return true;
  });
  if (!within_limit) return too_many("more than " + std::to_string(max_edges));
  // Grid order is hash order; sort so the edge list is reproducible.
  std::sort(g.edges.begin(), g.edges.end(), [](const Edge& a, const Edge& b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
  label_components(g);
  return g;
}

core::Expected<TrafficGraph> build_traffic_graph(const core::Frame& frame, const config::GraphConfig& config) {
  std::vector<core::AgentId> ids;
  std::vector<Eigen::Vector2d> positions;
  ids.reserve(frame.agents.size());
  positions.reserve(frame.agents.size());
  for (const core::Agent& a : frame.agents) {
    ids.push_back(a.id);
    positions.emplace_back(a.x_m, a.y_m);
  }
  return build_traffic_graph(std::move(ids), std::move(positions), config);
}

Eigen::SparseMatrix<double> TrafficGraph::adjacency() const {
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(edges.size() * 2);
  for (const Edge& e : edges) {
    t.emplace_back(e.i, e.j, e.weight);
    t.emplace_back(e.j, e.i, e.weight);
  }
  Eigen::SparseMatrix<double> a(size(), size());
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

Eigen::SparseMatrix<double> TrafficGraph::laplacian() const {
  Eigen::SparseMatrix<double> l = -adjacency();
  for (int i = 0; i < size(); ++i) l.coeffRef(i, i) += degree[i];
  l.makeCompressed();
  return l;
}

std::vector<Eigen::SparseMatrix<double>> TrafficGraph::component_laplacians() const {
  std::vector<int> local(size(), -1);
  for (const auto& rows : components) {
    for (std::size_t k = 0; k < rows.size(); ++k) local[rows[k]] = static_cast<int>(k);
  }
  std::vector<std::vector<Eigen::Triplet<double>>> t(components.size());
  for (int r = 0; r < size(); ++r) t[component_of[r]].emplace_back(local[r], local[r], degree[r]);
  for (const Edge& e : edges) {
    auto& c = t[component_of[e.i]];  // both ends share a component
    c.emplace_back(local[e.i], local[e.j], -e.weight);
    c.emplace_back(local[e.j], local[e.i], -e.weight);
  }
  std::vector<Eigen::SparseMatrix<double>> out;
  out.reserve(components.size());
  for (std::size_t c = 0; c < components.size(); ++c) {
    const auto n = static_cast<Eigen::Index>(components[c].size());
    out.emplace_back(n, n);
    out.back().setFromTriplets(t[c].begin(), t[c].end());
  }
  return out;
}

}  // namespace roadcast::graph

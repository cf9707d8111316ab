// The paper's weighted dynamic geometric graph (DGG) of one frame: agents are vertices, and two
// agents closer than mu share an edge of weight exp(-d / 1 m). L = D - A.
#pragma once

#include <stdexcept>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "core/expected.h"
#include "core/frame.h"
#include "graph_config.pb.h"

namespace roadcast::graph {

struct Edge {
  int i = 0;  // rows, i < j
  int j = 0;
  double distance_m = 0.0;
  double weight = 0.0;
};

struct TrafficGraph {
  std::vector<core::AgentId> ids;  // row order: the frame's agent order
  std::vector<Eigen::Vector2d> positions_m;
  double mu_m = 0.0;
  std::vector<Edge> edges;
  Eigen::VectorXd degree;  // weighted degree D(i,i) = sum_j A(i,j)
  // Connected components, ordered by their smallest agent id; each lists its rows in increasing
  // agent id order. The order depends on ids only, never on the row order of the frame.
  std::vector<std::vector<int>> components;
  std::vector<int> component_of;  // row -> index into components

  int size() const { return static_cast<int>(ids.size()); }
  Eigen::SparseMatrix<double> adjacency() const;
  Eigen::SparseMatrix<double> laplacian() const;
  // L restricted to each component, rows and columns in the component's order; one pass over edges.
  std::vector<Eigen::SparseMatrix<double>> component_laplacians() const;
};

// The frame's DGG, or why not: it would have more edges than GraphConfig.max_edges (found after at
// most max_edges + 1 of them; a refusal, not a fault). Throws std::invalid_argument for ids and
// positions of different counts or a mu_m not positive: a caller's bug.
core::Expected<TrafficGraph> build_traffic_graph(std::vector<core::AgentId> ids, std::vector<Eigen::Vector2d> positions_m,
                                                 const config::GraphConfig& config);
core::Expected<TrafficGraph> build_traffic_graph(const core::Frame& frame, const config::GraphConfig& config);

}  // namespace roadcast::graph

#include "steps/graph_conversion.h"

#include <limits>

namespace roadcast::steps {

::roadcast_msgs::msg::TrafficGraph to_graph_message(const std::string& source_id, const core::Frame& frame, const graph::GraphFrame& g,
                                                    const graph::AccumulatedDegreeTracker& degrees) {
  const int n = g.graph.size();
  const int k = g.spectrum.k;
  ::roadcast_msgs::msg::TrafficGraph m;
  m.source_id(source_id);
  m.stamp_ns(frame.stamp_ns);
  m.sequence_number(frame.sequence);
  m.mu_m(g.graph.mu_m);
  m.agent_ids(g.graph.ids);
  m.edges().reserve(g.graph.edges.size());
  for (const graph::Edge& e : g.graph.edges) {
    ::roadcast_msgs::msg::GraphEdge out;
    out.row_i(static_cast<std::uint32_t>(e.i));
    out.row_j(static_cast<std::uint32_t>(e.j));
    out.weight(e.weight);
    m.edges().push_back(out);
  }
  m.component_of_row(std::vector<std::uint32_t>(g.graph.component_of.begin(), g.graph.component_of.end()));
  m.component_count(static_cast<std::uint32_t>(g.graph.components.size()));
  m.k(static_cast<std::uint32_t>(k));
  // Row-major n x k from Eigen's column-major matrices.
  const Eigen::MatrixXd embedding = g.spectrum.agent_embedding(n);
  const Eigen::MatrixXd eigenvalues = g.spectrum.agent_eigenvalues(n);
  m.embedding().resize(static_cast<std::size_t>(n) * k);
  m.component_eigenvalues().resize(static_cast<std::size_t>(n) * k);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < k; ++j) {
      m.embedding()[static_cast<std::size_t>(i) * k + j] = embedding(i, j);
      m.component_eigenvalues()[static_cast<std::size_t>(i) * k + j] = eigenvalues(i, j);
    }
  }
  constexpr double kUndefined = std::numeric_limits<double>::quiet_NaN();
  for (int i = 0; i < n; ++i) {
    const core::AgentId id = g.graph.ids[i];
    m.theta().push_back(degrees.theta(id).value_or(kUndefined));
    m.theta_rate_distinct().push_back(degrees.theta_rate(id, config::BehaviorConfig::DISTINCT_NEIGHBOURS).value_or(kUndefined));
    m.theta_rate_weighted().push_back(degrees.theta_rate(id, config::BehaviorConfig::WEIGHTED_DEGREE).value_or(kUndefined));
    m.degree().push_back(g.graph.degree[i]);
  }
  return m;
}

}  // namespace roadcast::steps

#include "graph/graph_processor.h"

namespace roadcast::graph {

GraphProcessor::GraphProcessor(config::GraphConfig graph, config::SpectrumConfig spectrum, config::DegreeConfig degree,
                               std::size_t max_tracked_agents)
    : graph_config_(std::move(graph)), spectrum_config_(std::move(spectrum)), degrees_(degree, max_tracked_agents) {}

core::Expected<GraphFrame> GraphProcessor::process(const core::Frame& frame) {
  core::Expected<TrafficGraph> graph = build_traffic_graph(frame, graph_config_);
  if (!graph) return core::Unexpected{graph.error()};
  GraphFrame out{std::move(*graph), {}};
  out.spectrum = compute_spectrum(out.graph, spectrum_config_);
  if (spectrum_config_.align_to_previous()) aligner_.align(out.graph, out.spectrum);
  out.agents_evicted = degrees_.update(frame, out.graph);
  return out;
}

}  // namespace roadcast::graph

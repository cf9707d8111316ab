// The graph stage for one source: per frame, the DGG, its canonical and aligned spectrum, and the
// accumulated degrees. Stateful across frames (alignment, degrees); one instance per source. The
// roadcast-graph service and roadcast-inspect both run this.
#pragma once

#include <cstddef>
#include <limits>

#include "graph/accumulated_degree.h"
#include "graph/spectrum.h"
#include "graph/spectrum_aligner.h"
#include "graph/traffic_graph.h"
#include "graph_config.pb.h"

namespace roadcast::graph {

struct GraphFrame {
  TrafficGraph graph;
  Spectrum spectrum;
  std::size_t agents_evicted = 0;  // forgotten by the degree tracker at its agent cap
};

class GraphProcessor {
 public:
  // max_tracked_agents: the degree tracker's agent cap (a live source's SourceLimits; a recorded
  // scene read whole needs none).
  GraphProcessor(config::GraphConfig graph, config::SpectrumConfig spectrum, config::DegreeConfig degree,
                 std::size_t max_tracked_agents = std::numeric_limits<std::size_t>::max());

  // The frame's graph and spectrum, or why not (over GraphConfig.max_edges), found before any
  // state changes.
  core::Expected<GraphFrame> process(const core::Frame& frame);
  const AccumulatedDegreeTracker& degrees() const { return degrees_; }

 private:
  config::GraphConfig graph_config_;
  config::SpectrumConfig spectrum_config_;
  SpectrumAligner aligner_;
  AccumulatedDegreeTracker degrees_;
};

}  // namespace roadcast::graph

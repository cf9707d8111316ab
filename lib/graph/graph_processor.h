// The graph stage for one source: per frame, the DGG, its canonical and aligned spectrum, and the
// accumulated degrees. Stateful across frames (alignment, degrees); one instance per source. The
// roadcast-graph service and roadcast-inspect both run this.
#pragma once

#include "graph/accumulated_degree.h"
#include "graph/spectrum.h"
#include "graph/spectrum_aligner.h"
#include "graph/traffic_graph.h"
#include "graph_config.pb.h"

namespace roadcast::graph {

struct GraphFrame {
  TrafficGraph graph;
  Spectrum spectrum;
};

class GraphProcessor {
 public:
  GraphProcessor(config::GraphConfig graph, config::SpectrumConfig spectrum, config::DegreeConfig degree);

  GraphFrame process(const core::Frame& frame);
  const AccumulatedDegreeTracker& degrees() const { return degrees_; }

 private:
  config::GraphConfig graph_config_;
  config::SpectrumConfig spectrum_config_;
  SpectrumAligner aligner_;
  AccumulatedDegreeTracker degrees_;
};

}  // namespace roadcast::graph

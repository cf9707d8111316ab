// Runs the graph stage (graph::GraphProcessor) over a whole scene, as the roadcast-graph service
// would frame by frame, and keeps what reports need: per-frame graph sizes and compute time, and
// theta' of every agent at every frame where it is defined, in both variants.
#pragma once

#include <cstdint>
#include <vector>

#include "core/scene.h"
#include "inspect_config.pb.h"

namespace roadcast::offline {

struct ThetaRateSample {
  core::AgentId agent = 0;
  std::int64_t frame_index = 0;
  double distinct_neighbours = 0.0;  // DISTINCT_NEIGHBOURS theta' (1/s)
  double weighted_degree = 0.0;      // WEIGHTED_DEGREE theta' (1/s)

  double rate(config::BehaviorConfig::ThetaVariant variant) const {
    return variant == config::BehaviorConfig::WEIGHTED_DEGREE ? weighted_degree : distinct_neighbours;
  }
};

struct GraphStageRun {
  std::vector<double> edges;
  std::vector<double> components;
  std::vector<double> largest_component;
  std::vector<double> process_us;  // graph + spectrum + alignment + degrees, per frame
  std::vector<ThetaRateSample> rates;
  // Frames over the cost limit (GraphConfig.max_edges), skipped as roadcast-graph refuses them.
  std::int64_t frames_over_edge_limit = 0;
};

GraphStageRun run_graph_stage(const core::Scene& scene, const config::InspectConfig& config);

}  // namespace roadcast::offline

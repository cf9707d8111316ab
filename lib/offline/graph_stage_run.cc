#include "offline/graph_stage_run.h"

#include <algorithm>
#include <chrono>

#include "graph/graph_processor.h"

namespace roadcast::offline {

GraphStageRun run_graph_stage(const core::Scene& scene, const config::InspectConfig& config) {
  graph::GraphProcessor processor(config.graph(), config.spectrum(), config.degree());
  GraphStageRun run;
  for (const core::Frame& frame : scene.frames) {
    const auto start = std::chrono::steady_clock::now();
    const core::Expected<graph::GraphFrame> processed = processor.process(frame);
    if (!processed) {
      ++run.frames_over_edge_limit;
      continue;
    }
    const graph::GraphFrame& g = *processed;
    const auto stop = std::chrono::steady_clock::now();
    run.process_us.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
    run.edges.push_back(static_cast<double>(g.graph.edges.size()));
    run.components.push_back(static_cast<double>(g.graph.components.size()));
    std::size_t largest = 0;
    for (const auto& c : g.graph.components) largest = std::max(largest, c.size());
    run.largest_component.push_back(static_cast<double>(largest));
    for (const core::Agent& a : frame.agents) {
      const auto distinct = processor.degrees().theta_rate(a.id, config::BehaviorConfig::DISTINCT_NEIGHBOURS);
      const auto weighted = processor.degrees().theta_rate(a.id, config::BehaviorConfig::WEIGHTED_DEGREE);
      if (distinct && weighted) run.rates.push_back({a.id, frame.index, *distinct, *weighted});
    }
  }
  return run;
}

}  // namespace roadcast::offline

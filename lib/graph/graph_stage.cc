#include "graph/graph_stage.h"

namespace roadcast::graph {

GraphStage::GraphStage(const config::GraphServiceConfig& config, core::ServiceEventSink events, core::ReceiverClock clock)
    : sources_(
          config.validation(), config.sources(),
          [graph = config.graph(), spectrum = config.spectrum(), degree = config.degree(),
           max_agents = config.sources().max_tracked_agents()] { return GraphProcessor(graph, spectrum, degree, max_agents); },
          [](const GraphProcessor& p) { return p.degrees().tracked_agents(); }, events, std::move(clock)),
      events_(std::move(events)) {}

GraphStageResult GraphStage::process(const std::string& source_id, core::Frame& frame) {
  GraphStageResult result = sources_.run<GraphStageOutput>(source_id, frame, [&](GraphProcessor& processor, GraphStageResult& r) {
    core::Expected<GraphFrame> processed = processor.process(frame);
    if (!processed) return r.refuse(core::RejectReason::kTooManyEdges, processed.error());  // the source unchanged: no reset
    r.output = GraphStageOutput{std::move(*processed), &processor.degrees()};
  });
  if (result.output && result.output->frame.agents_evicted > 0 && events_) {
    events_(core::ServiceEvent::kAgentEvicted, source_id, result.output->frame.agents_evicted);
  }
  return result;
}

}  // namespace roadcast::graph

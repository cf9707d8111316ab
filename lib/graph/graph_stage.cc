#include "graph/graph_stage.h"

namespace roadcast::graph {

GraphStage::GraphStage(const config::GraphServiceConfig& config, core::ServiceEventSink events, core::ReceiverClock clock)
    : sources_(
          config.validation(), config.sources(),
          [config] { return GraphProcessor(config.graph(), config.spectrum(), config.degree(), config.sources().max_tracked_agents()); },
          events, std::move(clock)),
      events_(std::move(events)) {}

GraphStageResult GraphStage::process(const std::string& source_id, core::Frame& frame) {
  auto admitted = sources_.admit(source_id, frame);
  GraphStageResult result;
  result.validation = std::move(admitted.validation);
  result.missed_frames = admitted.missed_frames;
  if (admitted.state == nullptr) return result;
  auto refuse = [&](core::RejectReason reason, const std::string& what) {
    result.validation.frame_accepted = false;
    result.validation.rejections.push_back({reason, std::nullopt, what});
    return std::move(result);
  };
  std::optional<std::string> over_limit;
  const auto error = sources_.table().run_guarded(source_id, [&] {
    try {
      result.graph = admitted.state->process(frame);
    } catch (const EdgeLimitExceeded& e) {
      over_limit = e.what();  // thrown before anything of the source changed: no reset
    }
  });
  if (over_limit) return refuse(core::RejectReason::kTooManyEdges, *over_limit);
  if (error) return refuse(core::RejectReason::kInternalError, *error);
  if (result.graph->agents_evicted > 0 && events_) {
    events_(core::ServiceEvent::kAgentEvicted, source_id, result.graph->agents_evicted);
  }
  // Before the result points into the state: the source in hand is never the one let go.
  sources_.table().enforce_agent_budget(source_id, [](const GraphProcessor& p) { return p.degrees().tracked_agents(); });
  result.degrees = &admitted.state->degrees();
  return result;
}

std::size_t GraphStage::tracked_agents() const {
  std::size_t n = 0;
  sources_.table().for_each([&](const std::string&, const GraphProcessor& p) { n += p.degrees().tracked_agents(); });
  return n;
}

}  // namespace roadcast::graph

#include "graph/graph_stage.h"

namespace roadcast::graph {

GraphStage::GraphStage(const config::GraphServiceConfig& config)
    : sources_(config.validation(), [config] { return GraphProcessor(config.graph(), config.spectrum(), config.degree()); }) {}

GraphStageResult GraphStage::process(const std::string& source_id, core::Frame& frame) {
  auto admitted = sources_.admit(source_id, frame);
  GraphStageResult result;
  result.validation = std::move(admitted.validation);
  result.missed_frames = admitted.missed_frames;
  if (admitted.state == nullptr) return result;
  result.graph = admitted.state->process(frame);
  result.degrees = &admitted.state->degrees();
  return result;
}

}  // namespace roadcast::graph

#include "graph/graph_stage.h"

#include "core/validation_limits.h"

namespace roadcast::graph {

GraphStage::GraphStage(config::GraphServiceConfig config) : config_(std::move(config)) {}

GraphStageResult GraphStage::process(const std::string& source_id, core::Frame& frame) {
  GraphStageResult result;
  auto refuse = [&](core::RejectReason reason, std::string detail) {
    result.validation.frame_accepted = false;
    result.validation.rejections.push_back({reason, std::nullopt, std::move(detail)});
    return std::move(result);
  };
  if (source_id.size() > config_.validation().max_source_id_length()) {
    return refuse(core::RejectReason::kOversizedSourceId,
                  "source id of " + std::to_string(source_id.size()) + " characters, limit " +
                      std::to_string(config_.validation().max_source_id_length()));
  }
  auto it = sources_.find(source_id);
  if (it == sources_.end()) {
    if (sources_.size() >= config_.validation().max_sources()) {
      return refuse(core::RejectReason::kTooManySources,
                    "already " + std::to_string(sources_.size()) + " sources, limit " +
                        std::to_string(config_.validation().max_sources()));
    }
    auto source = std::make_unique<Source>(Source{core::FrameValidator(core::validation_limits(config_.validation())),
                                                  GraphProcessor(config_.graph(), config_.spectrum(), config_.degree()),
                                                  std::nullopt});
    // Keep the new source only once one of its frames is accepted.
    result.validation = source->validator.validate(frame);
    if (!result.validation.frame_accepted) return result;
    it = sources_.emplace(source_id, std::move(source)).first;
  } else {
    result.validation = it->second->validator.validate(frame);
    if (!result.validation.frame_accepted) return result;
  }
  Source& source = *it->second;
  if (source.last_sequence && frame.sequence > *source.last_sequence + 1) {
    result.missed_frames = frame.sequence - *source.last_sequence - 1;
  }
  source.last_sequence = frame.sequence;
  result.graph = source.processor.process(frame);
  result.degrees = &source.processor.degrees();
  return result;
}

}  // namespace roadcast::graph

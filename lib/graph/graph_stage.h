// The graph stage as a service runs it: frames from any number of sources, each admitted
// (core::SourceAdmission) and processed with its own GraphProcessor.
#pragma once

#include <optional>
#include <string>

#include "core/source_admission.h"
#include "graph/graph_processor.h"
#include "graph_service_config.pb.h"

namespace roadcast::graph {

struct GraphStageResult {
  core::ValidationResult validation;  // what was refused in this frame, and why
  std::optional<GraphFrame> graph;    // unset when the frame as a whole was refused
  const AccumulatedDegreeTracker* degrees = nullptr;  // the source's, after this frame
  // Frames of this source that never arrived: the gap in sequence numbers since its last frame.
  std::uint64_t missed_frames = 0;
};

class GraphStage {
 public:
  explicit GraphStage(const config::GraphServiceConfig& config);

  // `frame` is validated in place (bad agents removed) and then processed.
  GraphStageResult process(const std::string& source_id, core::Frame& frame);
  std::size_t sources() const { return sources_.sources(); }
  static constexpr const char* kMethod = "dgg-spectrum";

 private:
  core::SourceAdmission<GraphProcessor> sources_;
};

}  // namespace roadcast::graph

// The graph stage as a service runs it: frames from any number of sources, each validated and
// processed with its own state (validator, GraphProcessor). A refused frame or agent is counted
// and leaves every source's state as it was.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "core/frame_validator.h"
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
  explicit GraphStage(config::GraphServiceConfig config);

  // `frame` is validated in place (bad agents removed) and then processed.
  GraphStageResult process(const std::string& source_id, core::Frame& frame);
  std::size_t sources() const { return sources_.size(); }
  static constexpr const char* kMethod = "dgg-spectrum";

 private:
  struct Source {
    core::FrameValidator validator;
    GraphProcessor processor;
    std::optional<std::uint64_t> last_sequence;
  };
  config::GraphServiceConfig config_;
  std::map<std::string, std::unique_ptr<Source>> sources_;
};

}  // namespace roadcast::graph

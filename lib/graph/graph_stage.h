// The graph stage as a service runs it: frames from any number of sources, each admitted
// (core::SourceAdmission: order, state, content) and processed with its own GraphProcessor. A
// frame over the cost limit is refused (too_many_edges), its source unchanged; one whose
// processing throws is refused (internal_error) and its source reset; the stage goes on either way.
#pragma once

#include <optional>
#include <string>

#include "core/source_admission.h"
#include "core/stage_result.h"
#include "graph/graph_processor.h"
#include "graph_service_config.pb.h"

namespace roadcast::graph {

struct GraphStageOutput {
  GraphFrame frame;
  const AccumulatedDegreeTracker* degrees = nullptr;  // the source's, after this frame
};
using GraphStageResult = core::StageResult<GraphStageOutput>;

class GraphStage {
 public:
  GraphStage(const config::GraphServiceConfig& config, core::ServiceEventSink events = {}, core::ReceiverClock clock = core::steady_now_ns);

  // `frame` is validated in place (bad agents removed) and then processed.
  GraphStageResult process(const std::string& source_id, core::Frame& frame);
  // Evicts sources idle on the receiver's clock; the service calls it between samples too.
  void evict_idle() { sources_.table().evict_idle(); }
  std::size_t sources() const { return sources_.table().size(); }
  std::size_t tracked_agents() const { return sources_.tracked_agents(); }
  static constexpr const char* kMethod = "dgg-spectrum";

 private:
  core::SourceAdmission<GraphProcessor> sources_;
  core::ServiceEventSink events_;
};

}  // namespace roadcast::graph

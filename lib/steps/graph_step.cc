#include "steps/graph_step.h"

#include "steps/agent_frame_conversion.h"
#include "steps/graph_conversion.h"

namespace roadcast::steps {

GraphStep::GraphStep(const config::GraphServiceConfig& config, runtime::ServiceCounters& counters, core::ReceiverClock clock)
    : logs_(counters), stage_(config, logs_.events.sink(), std::move(clock)) {}

bool GraphStep::process(const ::roadcast_msgs::msg::AgentFrame& sample, ::roadcast_msgs::msg::TrafficGraph& out) {
  core::Frame frame = to_core_frame(sample);
  const graph::GraphStageResult r = stage_.process(sample.source_id(), frame);
  logs_.record(sample.source_id(), sample.sequence_number(), r);
  if (!r.output) return false;
  out = to_graph_message(sample.source_id(), frame, r.output->frame, *r.output->degrees);
  return true;
}

void GraphStep::housekeeping() {
  stage_.evict_idle();
  logs_.counters.set_state_size(stage_.sources(), stage_.tracked_agents());
}

}  // namespace roadcast::steps

#include "steps/tracker_input_step.h"

#include "steps/agent_frame_conversion.h"
#include "steps/tracked_objects_message.h"

namespace roadcast::steps {

TrackerInputStep::TrackerInputStep(const config::AutowareInputConfig& config, runtime::ServiceCounters& counters)
    : logs_(counters), input_(config) {}

bool TrackerInputStep::process(const ::autoware_perception_msgs::msg::TrackedObjects& sample, ::roadcast_msgs::msg::AgentFrame& out) {
  const core::StageResult<autoware::TrackedFrame> r = input_.process(to_tracked_objects(sample));
  // The tracker's messages carry no sequence number: a refusal is logged by the number the
  // frame would have had.
  logs_.record(input_.source_id(), r.output ? r.output->frame.sequence : input_.next_sequence(), r);
  if (!r.output) return false;
  out = to_agent_frame(input_.source_id(), r.output->frame);
  return true;
}

}  // namespace roadcast::steps

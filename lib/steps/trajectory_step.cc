#include "steps/trajectory_step.h"

#include "steps/agent_frame_conversion.h"
#include "steps/trajectory_conversion.h"

namespace roadcast::steps {

TrajectoryStep::TrajectoryStep(const config::TrajectoryServiceConfig& config, std::unique_ptr<forecast::TrajectoryPredictor> predictor,
                               runtime::ServiceCounters& counters, core::ReceiverClock clock)
    : logs_(counters), stage_(config, std::move(predictor), logs_.events.sink(), std::move(clock)), method_(stage_.predictor().method()) {}

bool TrajectoryStep::process(const ::roadcast_msgs::msg::AgentFrame& sample, ::roadcast_msgs::msg::TrajectoryForecast& out) {
  core::Frame frame = to_core_frame(sample);
  const forecast::TrajectoryStageResult r = stage_.process(sample.source_id(), frame);
  logs_.record(sample.source_id(), sample.sequence_number(), r);
  if (!r.output) return false;
  to_trajectory_message(sample.source_id(), frame.stamp_ns, frame.sequence, method_, stage_.step_ns(), stage_.shard(), *r.output, out);
  return true;
}

void TrajectoryStep::housekeeping() {
  stage_.evict_idle();
  logs_.counters.set_state_size(stage_.sources(), stage_.tracked_agents());
}

}  // namespace roadcast::steps

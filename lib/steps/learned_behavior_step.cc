#include "steps/learned_behavior_step.h"

#include "steps/agent_frame_conversion.h"
#include "steps/behavior_conversion.h"

namespace roadcast::steps {

LearnedBehaviorStep::LearnedBehaviorStep(const config::BehaviorServiceConfig& config, inference::BehaviorClassifierModel model,
                                         std::string method, runtime::ServiceCounters& counters, core::ReceiverClock clock)
    : logs_(counters), stage_(config, std::move(model), std::move(method), logs_.events.sink(), std::move(clock)) {}

bool LearnedBehaviorStep::process(const ::roadcast_msgs::msg::AgentFrame& sample, ::roadcast_msgs::msg::BehaviorForecast& out) {
  core::Frame frame = to_core_frame(sample);
  const inference::LearnedBehaviorStage::Result r = stage_.process(sample.source_id(), frame);
  logs_.record(sample.source_id(), sample.sequence_number(), r);
  if (!r.output) return false;
  out = to_behavior_message(sample.source_id(), frame.stamp_ns, frame.sequence, stage_.method(), 0.0, *r.output);
  return true;
}

void LearnedBehaviorStep::housekeeping() {
  stage_.evict_idle();
  logs_.counters.set_state_size(stage_.sources(), stage_.tracked_agents());
}

}  // namespace roadcast::steps

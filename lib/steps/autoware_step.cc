#include "steps/autoware_step.h"

#include "steps/agent_frame_conversion.h"
#include "steps/predicted_objects_message.h"
#include "steps/tracked_objects_message.h"
#include "steps/trajectory_conversion.h"

namespace roadcast::steps {

AutowareStep::AutowareStep(const config::AutowareAdapterConfig& config, runtime::ServiceCounters& counters, core::ReceiverClock clock)
    : logs_(counters),
      stage_(config, logs_.events.sink(), std::move(clock)),
      frame_id_(config.frame_id()),
      tracker_source_id_(config.tracker().source_id()) {}

bool AutowareStep::finish(const std::string& source_id, std::uint64_t sequence, autoware::AdapterStage::Result r,
                          ::autoware_perception_msgs::msg::PredictedObjects& out) {
  logs_.record(source_id, sequence, r);
  if (!r.output) return false;
  to_predicted_objects_message(*r.output, frame_id_, out);
  return true;
}

bool AutowareStep::process(const ::roadcast_msgs::msg::AgentFrame& sample, ::autoware_perception_msgs::msg::PredictedObjects& out) {
  return finish(sample.source_id(), sample.sequence_number(), stage_.add_agents(sample.source_id(), to_core_frame(sample)), out);
}

bool AutowareStep::process(const ::roadcast_msgs::msg::TrajectoryForecast& sample, ::autoware_perception_msgs::msg::PredictedObjects& out) {
  core::Expected<forecast::ForecastPart> part = to_forecast_part(sample);
  if (!part) {
    logs_.refusals.record(sample.source_id(), sample.sequence_number(), core::RejectReason::kMalformedSample, part.error());
    return false;
  }
  return finish(sample.source_id(), sample.sequence_number(), stage_.add_forecast(std::move(*part)), out);
}

bool AutowareStep::process(const ::autoware_perception_msgs::msg::TrackedObjects& sample,
                           ::autoware_perception_msgs::msg::PredictedObjects& out) {
  // The frame of this message, when it came first and waited for it.
  return finish(tracker_source_id_, tracked_received_++, stage_.add_tracked(tracker_source_id_, to_tracked_objects(sample)), out);
}

void AutowareStep::housekeeping() {
  stage_.expire();
  const autoware::FrameJoin::Held held = stage_.held();
  logs_.counters.set_state_size(held.sources, held.agents);
}

}  // namespace roadcast::steps

#include "dds/service_steps.h"

#include "dds/agent_frame_conversion.h"
#include "dds/forecast_conversion.h"
#include "dds/graph_conversion.h"
#include "dds/predicted_objects_message.h"

namespace roadcast::dds {

GraphStep::GraphStep(const config::GraphServiceConfig& config, runtime::ServiceCounters& counters, core::ReceiverClock clock)
    : logs_(counters), stage_(config, logs_.events.sink(), std::move(clock)) {}

bool GraphStep::process(const ::roadcast_msgs::msg::AgentFrame& sample, ::roadcast_msgs::msg::TrafficGraph& out) {
  core::Frame frame = to_core_frame(sample);
  const graph::GraphStageResult r = stage_.process(sample.source_id(), frame);
  logs_.record(sample.source_id(), sample.sequence_number(), r.validation, r.missed_frames);
  if (!r.graph) return false;
  out = to_graph_message(sample.source_id(), frame, *r.graph, *r.degrees);
  return true;
}

void GraphStep::housekeeping() {
  stage_.evict_idle();
  logs_.counters.set_state_size(stage_.sources(), stage_.tracked_agents());
}

TrajectoryStep::TrajectoryStep(const config::TrajectoryServiceConfig& config, std::unique_ptr<forecast::TrajectoryPredictor> predictor,
                               runtime::ServiceCounters& counters, core::ReceiverClock clock)
    : logs_(counters), stage_(config, std::move(predictor), logs_.events.sink(), std::move(clock)), method_(stage_.predictor().method()) {}

bool TrajectoryStep::process(const ::roadcast_msgs::msg::AgentFrame& sample, ::roadcast_msgs::msg::TrajectoryForecast& out) {
  core::Frame frame = to_core_frame(sample);
  const forecast::TrajectoryStageResult r = stage_.process(sample.source_id(), frame);
  logs_.record(sample.source_id(), sample.sequence_number(), r.validation, r.missed_frames);
  if (!r.accepted) return false;
  to_trajectory_message(sample.source_id(), frame.stamp_ns, frame.sequence, method_, stage_.step_ns(), stage_.shard(), r.forecasts, out);
  return true;
}

void TrajectoryStep::housekeeping() {
  stage_.evict_idle();
  logs_.counters.set_state_size(stage_.sources(), stage_.tracked_agents());
}

SpectralStep::SpectralStep(const config::SpectralServiceConfig& config, std::unique_ptr<forecast::SpectrumPredictor> predictor,
                           runtime::ServiceCounters& counters, core::ReceiverClock clock)
    : logs_(counters),
      variant_(config.variant()),
      stage_(config, std::move(predictor), logs_.events.sink(), std::move(clock)),
      method_(stage_.predictor().method()) {}

bool SpectralStep::process(const ::roadcast_msgs::msg::TrafficGraph& sample, ::roadcast_msgs::msg::SpectrumForecast& out) {
  std::string error;
  auto observation = to_spectrum_observation(sample, variant_, error);
  if (!observation) {
    logs_.refusals.record(sample.source_id(), sample.sequence_number(), core::RejectReason::kMalformedSample, error);
    stage_.note_refused(sample.source_id(), sample.sequence_number());
    return false;
  }
  const forecast::SpectralStageResult r = stage_.process(sample.source_id(), std::move(*observation));
  if (r.missed_frames > 0) logs_.counters.dropped(r.missed_frames);
  if (r.refused) {
    logs_.refusals.record(sample.source_id(), sample.sequence_number(), *r.refused, "the sample: " + r.detail);
    return false;
  }
  out = to_spectrum_forecast_message(sample.source_id(), method_, *r.forecast);
  return true;
}

void SpectralStep::housekeeping() {
  stage_.evict_idle();
  logs_.counters.set_state_size(stage_.sources(), stage_.tracked_agents());
}

BehaviorStep::BehaviorStep(const config::BehaviorServiceConfig& config, runtime::ServiceCounters& counters, core::ReceiverClock clock)
    : logs_(counters), stage_(config, logs_.events.sink(), std::move(clock)) {}

bool BehaviorStep::process(const ::roadcast_msgs::msg::SpectrumForecast& sample, ::roadcast_msgs::msg::BehaviorForecast& out) {
  std::string error;
  const auto rates = forecast_theta_rates(sample, error);
  if (!rates) {
    logs_.refusals.record(sample.source_id(), sample.sequence_number(), core::RejectReason::kMalformedSample, error);
    stage_.note_refused(sample.source_id(), sample.sequence_number());
    return false;
  }
  const auto r = stage_.process(sample.source_id(), sample.stamp_ns(), sample.sequence_number(), sample.agent_ids(), *rates);
  if (r.missed_frames > 0) logs_.counters.dropped(r.missed_frames);
  if (r.refused) {
    logs_.refusals.record(sample.source_id(), sample.sequence_number(), *r.refused, "the sample: " + r.detail);
    return false;
  }
  out = to_behavior_message(sample, stage_.method(), r.labels);
  return true;
}

void BehaviorStep::housekeeping() {
  stage_.evict_idle();
  logs_.counters.set_state_size(stage_.sources(), 0);
}

LearnedBehaviorStep::LearnedBehaviorStep(const config::BehaviorServiceConfig& config, behavior::BehaviorClassifierModel model,
                                         std::string method, runtime::ServiceCounters& counters, core::ReceiverClock clock)
    : logs_(counters), stage_(config, std::move(model), std::move(method), logs_.events.sink(), std::move(clock)) {}

bool LearnedBehaviorStep::process(const ::roadcast_msgs::msg::AgentFrame& sample, ::roadcast_msgs::msg::BehaviorForecast& out) {
  core::Frame frame = to_core_frame(sample);
  const behavior::LearnedBehaviorStage::Result r = stage_.process(sample.source_id(), frame);
  logs_.record(sample.source_id(), sample.sequence_number(), r.validation, r.missed_frames);
  if (!r.accepted) return false;
  out = to_behavior_message(sample.source_id(), frame.stamp_ns, frame.sequence, stage_.method(), 0.0, r.labels);
  return true;
}

void LearnedBehaviorStep::housekeeping() {
  stage_.evict_idle();
  logs_.counters.set_state_size(stage_.sources(), stage_.tracked_agents());
}

AutowareStep::AutowareStep(const config::AutowareAdapterConfig& config, runtime::ServiceCounters& counters, core::ReceiverClock clock)
    : logs_(counters), stage_(config, logs_.events.sink(), std::move(clock)), frame_id_(config.frame_id()) {}

bool AutowareStep::finish(const std::string& source_id, std::uint64_t sequence, const autoware::AdapterStage::Result& r,
                          ::autoware_perception_msgs::msg::PredictedObjects& out) {
  logs_.refusals.record(source_id, sequence, r.validation);
  if (!r.published) return false;
  to_predicted_objects_message(objects_, frame_id_, out);
  return true;
}

bool AutowareStep::process(const ::roadcast_msgs::msg::AgentFrame& sample, ::autoware_perception_msgs::msg::PredictedObjects& out) {
  return finish(sample.source_id(), sample.sequence_number(), stage_.add_agents(sample.source_id(), to_core_frame(sample), objects_), out);
}

bool AutowareStep::process(const ::roadcast_msgs::msg::TrajectoryForecast& sample, ::autoware_perception_msgs::msg::PredictedObjects& out) {
  std::string error;
  std::optional<forecast::ForecastPart> part = to_forecast_part(sample, error);
  if (!part) {
    logs_.refusals.record(sample.source_id(), sample.sequence_number(), core::RejectReason::kMalformedSample, error);
    return false;
  }
  return finish(sample.source_id(), sample.sequence_number(), stage_.add_forecast(std::move(*part), objects_), out);
}

void AutowareStep::housekeeping() {
  stage_.expire();
  const autoware::FrameJoin::Held held = stage_.held();
  logs_.counters.set_state_size(held.sources, held.agents);
}

}  // namespace roadcast::dds

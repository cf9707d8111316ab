#include "dds/service_steps.h"

#include "dds/agent_frame_conversion.h"
#include "dds/forecast_conversion.h"
#include "dds/graph_conversion.h"

namespace roadcast::dds {

GraphStep::GraphStep(const config::GraphServiceConfig& config, core::ServiceCounters& counters, core::ReceiverClock clock)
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

TrajectoryStep::TrajectoryStep(const config::TrajectoryServiceConfig& config,
                               std::unique_ptr<forecast::TrajectoryPredictor> predictor, core::ServiceCounters& counters,
                               core::ReceiverClock clock)
    : logs_(counters), stage_(config, std::move(predictor), logs_.events.sink(), std::move(clock)),
      method_(stage_.predictor().method()) {}

bool TrajectoryStep::process(const ::roadcast_msgs::msg::AgentFrame& sample, ::roadcast_msgs::msg::TrajectoryForecast& out) {
  core::Frame frame = to_core_frame(sample);
  const forecast::TrajectoryStageResult r = stage_.process(sample.source_id(), frame);
  logs_.record(sample.source_id(), sample.sequence_number(), r.validation, r.missed_frames);
  if (!r.accepted) return false;
  to_trajectory_message(sample.source_id(), frame.stamp_ns, frame.sequence, method_, stage_.step_ns(), stage_.shard(),
                        r.forecasts, out);
  return true;
}

void TrajectoryStep::housekeeping() {
  stage_.evict_idle();
  logs_.counters.set_state_size(stage_.sources(), stage_.tracked_agents());
}

SpectralStep::SpectralStep(const config::SpectralServiceConfig& config, std::unique_ptr<forecast::SpectrumPredictor> predictor,
                           core::ServiceCounters& counters, core::ReceiverClock clock)
    : logs_(counters), variant_(config.variant()), stage_(config, std::move(predictor), logs_.events.sink(), std::move(clock)),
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

BehaviorStep::BehaviorStep(const config::BehaviorServiceConfig& config, core::ServiceCounters& counters,
                           core::ReceiverClock clock)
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
                                         std::string method, core::ServiceCounters& counters, core::ReceiverClock clock)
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

}  // namespace roadcast::dds

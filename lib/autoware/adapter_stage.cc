#include "autoware/adapter_stage.h"

#include <fmt/format.h>

#include "core/stamp.h"
#include "core/validation_limits.h"

namespace roadcast::autoware {

AdapterStage::AdapterStage(const config::AutowareAdapterConfig& config, core::ServiceEventSink events, core::ReceiverClock clock)
    : limits_{config.sources().max_source_id_length(), config.validation().max_agents(), config.validation().max_abs_coordinate_m()},
      events_(std::move(events)),
      validator_(core::clear_road_limits(config.validation())),
      map_frame_(config.frame_id()),
      tracker_source_id_(config.has_tracker() ? std::optional<std::string>(config.tracker().source_id()) : std::nullopt),
      join_(config.max_pending_frames(), config.sources().max_tracked_agents_total(), core::seconds_to_ns(config.max_wait_s()), clock),
      tracker_(config.max_pending_frames(), core::seconds_to_ns(config.max_wait_s()), std::move(clock)),
      builder_(config) {}

bool AdapterStage::source_id_refused(const std::string& source_id, core::ValidationResult& validation) const {
  if (source_id.size() <= limits_.max_source_id_length) return false;
  validation.refuse(core::RejectReason::kOversizedSourceId,
                    fmt::format("source_id of {} bytes (at most {})", source_id.size(), limits_.max_source_id_length));
  return true;
}

void AdapterStage::refuse_part(PartRefusal refusal, core::ValidationResult& validation) {
  if (refusal == PartRefusal::kShardCountDiffers) {
    validation.refuse(core::RejectReason::kMalformedSample, "a forecast part whose shard_count differs from its frame's other parts");
  } else if (refusal == PartRefusal::kStepDiffers) {
    validation.refuse(core::RejectReason::kMalformedSample, "a forecast part whose step_ns differs from its frame's other parts");
  } else if (refusal == PartRefusal::kDuplicate) {
    validation.refuse(core::RejectReason::kMalformedSample, "a second copy of a part of a frame still waiting");
  }
}

void AdapterStage::report_given_up(const std::string& source_id) {
  const std::uint64_t given_up = join_.gave_up() + tracker_.frames_given_up();
  if (const std::uint64_t n = given_up - given_up_reported_; n > 0) {
    events_(core::ServiceEvent::kFrameGivenUp, source_id, n);
    given_up_reported_ = given_up;
  }
}

bool AdapterStage::stamp_refused(std::int64_t stamp_ns, core::ValidationResult& validation) {
  if (stamp_ns >= 0 && stamp_ns <= kMaxStampNs) return false;
  validation.refuse(
      core::RejectReason::kMalformedSample,
      fmt::format("stamp {} ns: builtin_interfaces/Time carries 0 to {} s (int32 seconds)", stamp_ns, kMaxStampNs / 1'000'000'000));
  return true;
}

void AdapterStage::publish(std::optional<JoinedFrame> joined, Result& r) {
  if (!joined) return;
  if (joined->source_id != tracker_source_id_ || joined->frame.agents.empty()) return build(*joined, {}, r);
  if (std::optional<TrackerIdentities::Met> met = tracker_.meet(std::move(*joined))) build(met->joined, met->identities, r);
}

void AdapterStage::build(const JoinedFrame& joined, const TrackerIdentities::ByAgent& identities, Result& r) {
  BuildCounts counts;
  builder_.build(joined, r.output.emplace(), counts, identities);
  core::ValidationResult& validation = r.validation;
  if (counts.forecasts_without_agent > 0) {
    validation.rejections.push_back({core::RejectReason::kMalformedSample, std::nullopt,
                                     fmt::format("{} forecasts for agents the frame does not hold", counts.forecasts_without_agent)});
  }
  if (counts.modes_not_finite > 0) {
    validation.rejections.push_back({core::RejectReason::kNonFiniteValue, std::nullopt,
                                     fmt::format("{} forecast modes with a non-finite mean or probability", counts.modes_not_finite)});
  }
  if (counts.modes_improbable > 0) {
    validation.rejections.push_back({core::RejectReason::kMalformedSample, std::nullopt,
                                     fmt::format("{} forecast modes with a probability outside [0, 1]", counts.modes_improbable)});
  }
  if (counts.modes_absurd > 0) {
    validation.rejections.push_back(
        {core::RejectReason::kAbsurdCoordinate, std::nullopt,
         fmt::format("{} forecast modes with a mean beyond {} m", counts.modes_absurd, limits_.max_abs_coordinate_m)});
  }
  if (const std::uint64_t cut = counts.modes_beyond_bound + counts.paths_cut; cut > 0) {
    events_(core::ServiceEvent::kForecastCut, joined.source_id, cut);
  }
  if (counts.paths_constant_velocity > 0) {
    events_(core::ServiceEvent::kPathConstantVelocity, joined.source_id, counts.paths_constant_velocity);
  }
}

AdapterStage::Result AdapterStage::add_agents(const std::string& source_id, core::Frame frame) {
  Result r;
  if (source_id_refused(source_id, r.validation) || stamp_refused(frame.stamp_ns, r.validation)) return r;
  const bool clear_road = frame.agents.empty();  // as sent: not a frame whose agents were all refused
  r.validation = validator_.validate(frame);
  if (!r.validation.frame_accepted) return r;
  if (clear_road) {  // no forecast to wait for: out at once
    publish(JoinedFrame{source_id, std::move(frame), 0, {}}, r);
    return r;
  }
  PartRefusal refusal = PartRefusal::kNone;
  std::optional<JoinedFrame> joined = join_.add_agents(source_id, std::move(frame), refusal);
  refuse_part(refusal, r.validation);
  publish(std::move(joined), r);
  report_given_up(source_id);  // a new frame may have pushed out the oldest waiting
  return r;
}

AdapterStage::Result AdapterStage::add_forecast(forecast::ForecastPart part) {
  Result r;
  if (source_id_refused(part.source_id, r.validation) || stamp_refused(part.stamp_ns, r.validation)) return r;
  if (part.step_ns <= 0 || part.step_ns > kMaxStepNs) {
    r.validation.refuse(core::RejectReason::kMalformedSample, fmt::format("step_ns {}: a step is over 0 and at most 60 s", part.step_ns));
    return r;
  }
  if (part.shard_count > kMaxShardCount) {
    r.validation.refuse(
        core::RejectReason::kMalformedSample,
        fmt::format("shard_count {}: the trajectory workers split a frame {} ways at most", part.shard_count, kMaxShardCount));
    return r;
  }
  if (part.agents.size() > limits_.max_agents) {
    r.validation.refuse(core::RejectReason::kTooManyAgents, fmt::format("{} agents (at most {})", part.agents.size(), limits_.max_agents));
    return r;
  }
  const std::string source_id = part.source_id;
  PartRefusal refusal = PartRefusal::kNone;
  std::optional<JoinedFrame> joined = join_.add_forecast(std::move(part), refusal);
  refuse_part(refusal, r.validation);
  publish(std::move(joined), r);
  report_given_up(source_id);
  return r;
}

AdapterStage::Result AdapterStage::add_tracked(const std::string& source_id, const TrackedObjects& objects) {
  Result r;
  if (source_id_refused(source_id, r.validation)) return r;
  const core::Expected<TrackedFrame> tracked = to_tracked_frame(objects, map_frame_, 0);
  if (!tracked) {
    r.validation.refuse(core::RejectReason::kMalformedSample, tracked.error());
    return r;
  }
  if (std::optional<TrackerIdentities::Met> met = tracker_.add(source_id, *tracked)) build(met->joined, met->identities, r);
  report_given_up(source_id);
  return r;
}

void AdapterStage::expire() {
  tracker_.expire();
  join_.expire();
  report_given_up("");
}

}  // namespace roadcast::autoware

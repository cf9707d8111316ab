// roadcast-autoware's processing, free of DDS: rc/agents frames (checked as the services check
// them) and rc/trajectory_forecast parts in, joined per frame (autoware::FrameJoin), out as
// PredictedObjects once a frame is complete. What Autoware's types cannot carry is refused, not
// wrapped or passed on: a stamp outside builtin_interfaces/Time's int32 seconds, a step outside
// (0, 60 s] or unlike its frame's other parts', more shards than the trajectory workers make, a
// mode probability outside [0, 1]. Everything left out is counted: refused agents and samples by
// reason, frames given up and forecasts cut to Autoware's bounds as events.
#pragma once

#include <string>

#include "autoware/frame_join.h"
#include "autoware/predicted_objects.h"
#include "autoware/predicted_objects_builder.h"
#include "autoware/tracked_objects.h"
#include "autoware/tracker_identities.h"
#include "autoware_adapter_config.pb.h"
#include "core/frame_validator.h"
#include "core/receiver_clock.h"
#include "core/service_event.h"
#include "core/stage_result.h"

namespace roadcast::autoware {

class AdapterStage {
 public:
  AdapterStage(const config::AutowareAdapterConfig& config, core::ServiceEventSink events, core::ReceiverClock clock = core::steady_now_ns);

  // Each returns what was refused and, when the part completed its frame, the frame's objects.
  // The adapter keeps no order per source: missed_frames stays 0. A frame without agents (a clear
  // road) goes out at once as PredictedObjects without objects, whatever
  // validation.reject_empty_frames says: planning keeps the last objects it heard of.
  using Result = core::StageResult<PredictedObjects>;
  Result add_agents(const std::string& source_id, core::Frame frame);
  Result add_forecast(forecast::ForecastPart part);
  // Autoware's tracker's message of which `source_id`'s frame of the same stamp was made: its
  // objects' UUIDs, classifications, shapes and existence probabilities go out with that frame's
  // objects. With config.tracker set, a frame of tracker.source_id with agents goes out only with
  // its message (autoware::TrackerIdentities), and is given up without it. Refused whole
  // (malformed_sample) in another frame than the config's frame_id.
  Result add_tracked(const std::string& source_id, const TrackedObjects& objects);
  // Gives up the frames, and lets go of the tracker's messages, that waited too long.
  void expire();
  std::size_t pending_frames() const { return join_.pending(); }
  FrameJoin::Held held() const { return join_.held(); }

 private:
  static constexpr std::int64_t kMaxStampNs = std::int64_t{2'147'483'647} * 1'000'000'000 + 999'999'999;
  static constexpr std::int64_t kMaxStepNs = 60'000'000'000;
  static constexpr std::uint32_t kMaxShardCount = 1024;  // TrajectoryServiceConfig.shard_count's bound

  bool source_id_refused(const std::string& source_id, core::ValidationResult& validation) const;
  static bool stamp_refused(std::int64_t stamp_ns, core::ValidationResult& validation);
  static void refuse_part(PartRefusal refusal, core::ValidationResult& validation);
  // The joined frame's objects as r.output once it has its tracker's identities (at once for a
  // source the tracker does not feed), what the build left out counted in r.validation.
  void publish(std::optional<JoinedFrame> joined, Result& r);
  void build(const JoinedFrame& joined, const TrackerIdentities::ByAgent& identities, Result& r);
  void report_given_up(const std::string& source_id);

  // What it checks a part against, read from the config at construction.
  struct Limits {
    std::size_t max_source_id_length = 0;
    std::size_t max_agents = 0;
    double max_abs_coordinate_m = 0.0;
  };
  Limits limits_;
  core::ServiceEventSink events_;
  core::FrameValidator validator_;
  std::string map_frame_;
  std::optional<std::string> tracker_source_id_;  // whose frames wait for the tracker's message
  FrameJoin join_;
  TrackerIdentities tracker_;
  PredictedObjectsBuilder builder_;
  std::uint64_t given_up_reported_ = 0;
};

}  // namespace roadcast::autoware

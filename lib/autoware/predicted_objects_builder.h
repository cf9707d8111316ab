// A joined frame (its agents and their trajectory forecasts) as Autoware's PredictedObjects. Each
// agent of the frame is one object: a UUID from its source and id, its class as Autoware's label,
// its pose (heading as yaw), its velocity in its own frame, a bounding box from its length and
// width (height by class), and one PredictedPath per mode, most likely first: the agent's pose at
// the frame's stamp, then the mode's mean position at each step, each pose turned to the path's
// direction of travel, time_step the forecast's step, confidence the mode's probability; a mode
// that goes on past the end of the map's lanes ends where they do (its first step at least). An agent
// without a forecast gets one constant-velocity path, as Autoware's prediction never leaves an
// object without one. The forecast's spread has no field in PredictedPath and is not carried
// (rc/trajectory_forecast has it).
#pragma once

#include <cstddef>
#include <cstdint>

#include "autoware/frame_join.h"
#include "autoware/predicted_objects.h"
#include "autoware/tracker_identities.h"
#include "autoware_adapter_config.pb.h"

namespace roadcast::autoware {

// Autoware's bounds: PredictedObjectKinematics.predicted_paths <= 10, PredictedPath.path <= 100.
inline constexpr std::size_t kMaxPaths = 10;
inline constexpr std::size_t kMaxPathPoses = 100;

// What a build left out, for the adapter to count: never silently.
struct BuildCounts {
  std::uint64_t forecasts_without_agent = 0;  // a forecast for an id the frame does not hold
  std::uint64_t modes_beyond_bound = 0;       // modes past an agent's first 10 (the most likely: the service sorts them)
  std::uint64_t paths_cut = 0;                // paths longer than 100 poses, cut to 100
  std::uint64_t modes_not_finite = 0;         // a mode with a non-finite mean or probability: left out
  std::uint64_t modes_absurd = 0;             // a mode with a mean beyond validation.max_abs_coordinate_m: left out
  std::uint64_t modes_improbable = 0;         // a mode with a probability outside [0, 1]: left out
  std::uint64_t paths_constant_velocity = 0;  // objects without a forecast, given a constant-velocity path
};

class PredictedObjectsBuilder {
 public:
  explicit PredictedObjectsBuilder(const config::AutowareAdapterConfig& config);
  // Into `out`, reusing its storage. An agent found in `tracker` carries the tracker's UUID,
  // classification, shape and existence probability instead of RoadCast's.
  void build(const JoinedFrame& joined, PredictedObjects& out, BuildCounts& counts, const TrackerIdentities::ByAgent& tracker = {}) const;

 private:
  void add_path(const forecast::TrajectoryMode& mode, std::int64_t step_ns, PredictedObject& object, BuildCounts& counts) const;
  // The one path of an object without a forecast: on at its velocity (standing when unmeasured).
  void add_constant_velocity_path(const core::Agent& agent, std::int64_t step_ns, PredictedObject& object) const;

  // What it reads of the adapter's config, at construction.
  config::AutowareAdapterConfig::ClassHeights height_;
  double max_abs_coordinate_m_;
  double min_heading_step_m_;
  double unmeasured_speed_variance_;  // (unmeasured_speed_sigma_mps)^2
  double existence_probability_;
  double constant_velocity_horizon_s_;
};

ObjectLabel object_label(core::AgentClass cls);
// shape.dimensions.z of an object of the class: rc/agents carries length and width, not height.
double class_height_m(const config::AutowareAdapterConfig::ClassHeights& heights, core::AgentClass cls);

}  // namespace roadcast::autoware

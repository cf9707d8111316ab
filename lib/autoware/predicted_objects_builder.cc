#include "autoware/predicted_objects_builder.h"

#include <cmath>
#include <unordered_map>

#include "autoware/object_uuid.h"

namespace roadcast::autoware {

ObjectLabel object_label(core::AgentClass cls) {
  switch (cls) {
    case core::AgentClass::kCar:
      return ObjectLabel::kCar;
    case core::AgentClass::kTruck:
      return ObjectLabel::kTruck;
    case core::AgentClass::kCyclist:
      return ObjectLabel::kBicycle;
    case core::AgentClass::kPedestrian:
      return ObjectLabel::kPedestrian;
    case core::AgentClass::kOther:
      return ObjectLabel::kUnknown;
  }
  return ObjectLabel::kUnknown;
}

PredictedObjectsBuilder::PredictedObjectsBuilder(const config::AutowareAdapterConfig& config)
    : height_(config.height()),
      max_abs_coordinate_m_(config.validation().max_abs_coordinate_m()),
      min_heading_step_m_(config.min_heading_step_m()),
      unmeasured_speed_variance_(config.unmeasured_speed_sigma_mps() * config.unmeasured_speed_sigma_mps()),
      existence_probability_(config.existence_probability()),
      constant_velocity_horizon_s_(config.constant_velocity_horizon_s()) {}

double class_height_m(const config::AutowareAdapterConfig::ClassHeights& h, core::AgentClass cls) {
  switch (cls) {
    case core::AgentClass::kCar:
      return h.car_m();
    case core::AgentClass::kTruck:
      return h.truck_m();
    case core::AgentClass::kCyclist:
      return h.cyclist_m();
    case core::AgentClass::kPedestrian:
      return h.pedestrian_m();
    case core::AgentClass::kOther:
      return h.other_m();
  }
  return h.other_m();
}

void PredictedObjectsBuilder::add_path(const forecast::TrajectoryMode& mode, std::int64_t step_ns, PredictedObject& object,
                                       BuildCounts& counts) const {
  const forecast::GaussianSteps& steps = mode.steps;
  const double* xs = steps.column(forecast::GaussianSteps::kMeanX);
  const double* ys = steps.column(forecast::GaussianSteps::kMeanY);
  bool finite = std::isfinite(mode.probability);
  bool plausible = true;
  // Means as far out as the agents may be: beyond, a step's length would overflow to infinity.
  const double max_abs = max_abs_coordinate_m_;
  for (std::size_t s = 0; finite && plausible && s < steps.size(); ++s) {
    finite = std::isfinite(xs[s]) && std::isfinite(ys[s]);
    plausible = std::abs(xs[s]) <= max_abs && std::abs(ys[s]) <= max_abs;
  }
  if (!finite || !plausible) {
    ++(finite ? counts.modes_absurd : counts.modes_not_finite);
    return;
  }
  if (!(mode.probability >= 0 && mode.probability <= 1)) {
    ++counts.modes_improbable;
    return;
  }
  PredictedPath& path = object.paths.emplace_back();
  path.time_step_ns = step_ns;
  path.confidence = static_cast<float>(mode.probability);
  // A path ends where the map's lanes end, as Autoware's node ends it at its reference path's end
  // (at least one step on).
  const std::size_t on_lanes = steps.size() - std::min(mode.steps_past_lanes, steps.size() > 0 ? steps.size() - 1 : 0);
  const std::size_t poses = std::min(on_lanes + 1, kMaxPathPoses);
  if (on_lanes + 1 > kMaxPathPoses) ++counts.paths_cut;
  path.poses.resize(poses);
  path.poses[0] = object.pose;
  const double min_step = min_heading_step_m_;
  for (std::size_t i = 1; i < poses; ++i) {
    const PlanarPose& before = path.poses[i - 1];
    PlanarPose& p = path.poses[i];
    p.x_m = xs[i - 1];
    p.y_m = ys[i - 1];
    const double dx = p.x_m - before.x_m, dy = p.y_m - before.y_m;
    const double length = std::sqrt(dx * dx + dy * dy);
    // The direction it arrives from: a standing agent's noise does not spin it.
    if (length >= min_step && length > 0.0) {
      p.cos_yaw = dx / length;
      p.sin_yaw = dy / length;
    } else {
      p.cos_yaw = before.cos_yaw;
      p.sin_yaw = before.sin_yaw;
    }
  }
}

void PredictedObjectsBuilder::add_constant_velocity_path(const core::Agent& agent, std::int64_t step_ns, PredictedObject& object) const {
  PredictedPath& path = object.paths.emplace_back();
  path.time_step_ns = step_ns;
  path.confidence = 1.0F;
  const double step_s = static_cast<double>(step_ns) * 1e-9;
  const auto steps = static_cast<std::size_t>(std::llround(constant_velocity_horizon_s_ / step_s));
  const std::size_t poses = std::min(steps + 1, kMaxPathPoses);
  const double vx = agent.has_velocity ? agent.vx_mps : 0.0, vy = agent.has_velocity ? agent.vy_mps : 0.0;
  path.poses.resize(poses, object.pose);
  for (std::size_t i = 1; i < poses; ++i) {
    const double t_s = static_cast<double>(i) * step_s;
    path.poses[i].x_m = object.pose.x_m + vx * t_s;
    path.poses[i].y_m = object.pose.y_m + vy * t_s;
  }
}

void PredictedObjectsBuilder::build(const JoinedFrame& joined, PredictedObjects& out, BuildCounts& counts,
                                    const TrackerIdentities::ByAgent& tracker) const {
  out.stamp_ns = joined.frame.stamp_ns;
  out.objects.resize(joined.frame.agents.size());
  std::unordered_map<core::AgentId, std::size_t> row_of;
  row_of.reserve(joined.frame.agents.size());
  const double unknown_variance = unmeasured_speed_variance_;
  for (std::size_t i = 0; i < joined.frame.agents.size(); ++i) {
    const core::Agent& a = joined.frame.agents[i];
    row_of[a.id] = i;
    PredictedObject& o = out.objects[i];
    o.uuid = object_uuid(joined.source_id, a.id);
    o.classification.assign(1, {static_cast<std::uint8_t>(object_label(a.cls)), 1.0F});
    o.existence_probability = existence_probability_;
    o.pose = planar_pose(a.x_m, a.y_m, a.heading_rad);
    o.pose_covariance.fill(0.0);
    o.twist_covariance.fill(0.0);
    if (a.has_velocity) {
      const double c = o.pose.cos_yaw, s = o.pose.sin_yaw;
      o.longitudinal_mps = a.vx_mps * c + a.vy_mps * s;
      o.lateral_mps = -a.vx_mps * s + a.vy_mps * c;
    } else {
      o.longitudinal_mps = 0.0;
      o.lateral_mps = 0.0;
      o.twist_covariance[0] = unknown_variance;      // (x, x)
      o.twist_covariance[6 + 1] = unknown_variance;  // (y, y)
    }
    o.shape = {ObjectShape::kBoundingBox, {}, a.length_m, a.width_m, class_height_m(height_, a.cls)};
    if (const auto t = tracker.find(a.id); t != tracker.end()) {
      o.uuid = t->second.uuid;
      o.classification = t->second.classification;
      o.shape = t->second.shape;
      o.existence_probability = t->second.existence_probability;
    }
    o.paths.clear();
  }
  for (const forecast::AgentForecast& f : joined.forecasts) {
    const auto it = row_of.find(f.id);
    if (it == row_of.end()) {
      ++counts.forecasts_without_agent;
      continue;
    }
    PredictedObject& o = out.objects[it->second];
    for (const forecast::TrajectoryMode& mode : f.modes) {
      if (o.paths.size() == kMaxPaths) {
        ++counts.modes_beyond_bound;
        continue;
      }
      add_path(mode, joined.step_ns, o, counts);
    }
  }
  for (std::size_t i = 0; i < out.objects.size(); ++i) {
    if (!out.objects[i].paths.empty()) continue;
    add_constant_velocity_path(joined.frame.agents[i], joined.step_ns, out.objects[i]);
    ++counts.paths_constant_velocity;
  }
}

}  // namespace roadcast::autoware

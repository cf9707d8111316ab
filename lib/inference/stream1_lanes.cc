#include "inference/stream1_lanes.h"

#include <utility>
#include <vector>

#include "core/stamp.h"

namespace roadcast::inference {

Stream1Lanes::Stream1Lanes(std::shared_ptr<const lanes::MapLanes> map, const lanes::MapBasedParameters& parameters)
    : paths_(std::move(map), parameters) {}

void Stream1Lanes::add_to(Stream1Observation& o, const Eigen::Matrix2Xd& observed_m, const Stream1Geometry& g, bool vehicle) const {
  o.lanes.setZero(lane_input_size(g));
  if (g.lane_paths < 1) return;
  // The observed positions as a track on the model's step: what serving and training both see.
  const std::int64_t step_ns = core::seconds_to_ns(g.step_s);
  forecast::Track track;
  for (Eigen::Index t = 0; t < observed_m.cols(); ++t) track.push_back({t * step_ns, observed_m(0, t), observed_m(1, t)});
  const forecast::TrajectoryRequest request{step_ns, g.predicted_steps, g.lane_paths};
  // The steps the lanes read; scratch kept from agent to agent (this runs for every vehicle of every frame).
  thread_local std::vector<std::size_t> points;
  points.resize(static_cast<std::size_t>(g.lane_points));
  for (int q = 0; q < g.lane_points; ++q) points[static_cast<std::size_t>(q)] = static_cast<std::size_t>(lane_point_step(g, q));
  const std::optional<forecast::TrajectoryPrediction> paths = paths_.predict_one(track, request, vehicle, points);
  // Constant velocity off the map is no lane.
  if (!paths || paths->method != lanes::MapBasedPredictor::kMethod) return;
  for (int p = 0; p < static_cast<int>(paths->modes.size()) && p < g.lane_paths; ++p) {
    const forecast::TrajectoryMode& mode = paths->modes[static_cast<std::size_t>(p)];
    o.lanes(lane_slot_row(g, p)) = 1.0;
    o.lanes(lane_slot_row(g, p) + 1) = mode.probability;
    for (int q = 0; q < g.lane_points; ++q) {
      const forecast::GaussianStep at = mode.steps[static_cast<std::size_t>(q)];
      o.lanes.segment<2>(lane_point_row(g, p, q)) = o.frame.to_agent({at.mean_x_m, at.mean_y_m});
    }
  }
}

}  // namespace roadcast::inference

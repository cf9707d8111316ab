#include "forecast/constant_velocity_predictor.h"

#include <stdexcept>

#include "core/stamp.h"

namespace roadcast::forecast {

ConstantVelocityPredictor::ConstantVelocityPredictor(ConstantVelocityParameters p) : p_(p) {
  if (p_.velocity_steps < 1) throw std::invalid_argument("constant velocity: velocity_steps must be at least 1");
}

std::string ConstantVelocityPredictor::method() const { return "constant-velocity-k" + std::to_string(p_.velocity_steps); }

std::vector<std::optional<TrajectoryPrediction>> ConstantVelocityPredictor::predict(const std::vector<const Track*>& tracks,
                                                                                    const TrajectoryRequest& request,
                                                                                    const NeighbourTracks& /*unread*/) {
  const std::string name = method();
  std::vector<std::optional<TrajectoryPrediction>> out;
  out.reserve(tracks.size());
  for (const auto* track : tracks) {
    auto steps = predict_one(*track, request);
    out.push_back(steps ? std::optional<TrajectoryPrediction>({{TrajectoryMode{1.0, std::move(*steps)}}, name}) : std::nullopt);
  }
  return out;
}

std::optional<GaussianSteps> ConstantVelocityPredictor::predict_one(const Track& track, const TrajectoryRequest& r) const {
  if (track.size() < static_cast<std::size_t>(p_.velocity_steps) + 1) return std::nullopt;
  const TrackSample& last = track.back();
  const TrackSample& first = track[track.size() - 1 - static_cast<std::size_t>(p_.velocity_steps)];
  const double dt_s = static_cast<double>(core::stamp_diff_ns(last.stamp_ns, first.stamp_ns)) * 1e-9;
  if (!(dt_s > 0)) return std::nullopt;
  const double vx = (last.x_m - first.x_m) / dt_s, vy = (last.y_m - first.y_m) / dt_s;
  GaussianSteps steps(static_cast<std::size_t>(std::max(r.steps, 0)));
  for (int s = 0; s < r.steps; ++s) {
    const double t = static_cast<double>(s + 1) * static_cast<double>(r.step_ns) * 1e-9;
    const double sigma = p_.sigma0_m + p_.sigma_growth_mps * t;
    steps.set(static_cast<std::size_t>(s), {last.x_m + vx * t, last.y_m + vy * t, sigma, sigma, 0.0});
  }
  return steps;
}

}  // namespace roadcast::forecast

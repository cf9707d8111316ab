#include "forecast/trajectory_stage.h"

#include <cmath>

#include "forecast/constant_velocity_predictor.h"

namespace roadcast::forecast {

TrajectoryStage::TrajectoryStage(const config::TrajectoryServiceConfig& config, std::unique_ptr<TrajectoryPredictor> predictor)
    : sources_(config.validation(),
               [config] {
                 return AgentHistory(static_cast<std::size_t>(config.history_samples()),
                                     std::llround(config.forget_after_s() * 1e9));
               }),
      predictor_(std::move(predictor)),
      request_{std::llround(config.step_s() * 1e9), config.horizon_steps()} {}

TrajectoryStageResult TrajectoryStage::process(const std::string& source_id, core::Frame& frame) {
  auto admitted = sources_.admit(source_id, frame);
  TrajectoryStageResult r;
  r.validation = std::move(admitted.validation);
  r.missed_frames = admitted.missed_frames;
  if (admitted.state == nullptr) return r;
  r.accepted = true;
  AgentHistory& history = *admitted.state;
  history.update(frame);
  for (const core::Agent& a : frame.agents) {
    const auto* track = history.track(a.id);
    if (track == nullptr) continue;
    if (auto steps = predictor_->predict(*track, request_)) r.forecasts.push_back({a.id, std::move(*steps)});
  }
  return r;
}

std::unique_ptr<TrajectoryPredictor> make_trajectory_predictor(const config::TrajectoryServiceConfig& config) {
  const auto& cv = config.constant_velocity();
  return std::make_unique<ConstantVelocityPredictor>(
      ConstantVelocityParameters{cv.velocity_steps(), cv.sigma0_m(), cv.sigma_growth_mps()});
}

}  // namespace roadcast::forecast

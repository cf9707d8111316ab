#include "forecast/trajectory_stage.h"

#include <cmath>

namespace roadcast::forecast {

TrajectoryStage::TrajectoryStage(const config::TrajectoryServiceConfig& config, std::unique_ptr<TrajectoryPredictor> predictor)
    : sources_(config.validation(),
               [config] {
                 return AgentHistory(static_cast<std::size_t>(config.history_samples()),
                                     std::llround(config.forget_after_s() * 1e9));
               }),
      predictor_(std::move(predictor)),
      request_{std::llround(config.step_s() * 1e9), config.horizon_steps()},
      shard_(config.shard_index(), config.shard_count()) {}

TrajectoryStageResult TrajectoryStage::process(const std::string& source_id, core::Frame& frame) {
  auto admitted = sources_.admit(source_id, frame);
  TrajectoryStageResult r;
  r.validation = std::move(admitted.validation);
  r.missed_frames = admitted.missed_frames;
  if (admitted.state == nullptr) return r;
  r.accepted = true;
  if (shard_.count() > 1) std::erase_if(frame.agents, [&](const core::Agent& a) { return !shard_.owns(a.id); });
  AgentHistory& history = *admitted.state;
  history.update(frame);
  std::vector<const std::deque<TrackSample>*> tracks;
  std::vector<core::AgentId> ids;
  for (const core::Agent& a : frame.agents) {
    if (const auto* track = history.track(a.id)) {
      tracks.push_back(track);
      ids.push_back(a.id);
    }
  }
  auto predicted = predictor_->predict(tracks, request_);
  for (std::size_t k = 0; k < ids.size(); ++k) {
    if (predicted[k]) r.forecasts.push_back({ids[k], std::move(*predicted[k])});
  }
  return r;
}

}  // namespace roadcast::forecast

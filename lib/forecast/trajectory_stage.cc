#include "forecast/trajectory_stage.h"

#include <cmath>

namespace roadcast::forecast {

TrajectoryStage::TrajectoryStage(const config::TrajectoryServiceConfig& config, std::unique_ptr<TrajectoryPredictor> predictor,
                                 core::ServiceEventSink events, core::ReceiverClock clock)
    : sources_(config.validation(), config.sources(),
               [config] {
                 return AgentHistory({std::llround(config.history_s() * 1e9), std::llround(config.step_s() * 0.5e9),
                                      std::llround(config.max_gap_s() * 1e9), std::llround(config.forget_after_s() * 1e9),
                                      config.sources().max_tracked_agents()});
               },
               events, std::move(clock)),
      events_(std::move(events)),
      predictor_(std::move(predictor)),
      request_{std::llround(config.step_s() * 1e9), config.horizon_steps(), static_cast<int>(config.published_modes())},
      shard_(config.shard_index(), config.shard_count()) {}

TrajectoryStageResult TrajectoryStage::process(const std::string& source_id, core::Frame& frame) {
  auto admitted = sources_.admit(source_id, frame);
  TrajectoryStageResult r;
  r.validation = std::move(admitted.validation);
  r.missed_frames = admitted.missed_frames;
  if (admitted.state == nullptr) return r;
  if (shard_.count() > 1) std::erase_if(frame.agents, [&](const core::Agent& a) { return !shard_.owns(a.id); });
  AgentHistory& history = *admitted.state;
  const auto error = sources_.table().run_guarded(source_id, [&] {
    if (const std::size_t evicted = history.update(frame); evicted > 0 && events_) {
      events_(core::ServiceEvent::kAgentEvicted, source_id, evicted);
    }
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
      if (predicted[k]) r.forecasts.push_back({ids[k], std::move(predicted[k]->modes), std::move(predicted[k]->method)});
    }
  });
  if (error) {
    r.forecasts.clear();
    r.validation.frame_accepted = false;
    r.validation.rejections.push_back({core::RejectReason::kInternalError, std::nullopt, *error});
    return r;
  }
  r.accepted = true;
  return r;
}

std::size_t TrajectoryStage::tracked_agents() const {
  std::size_t n = 0;
  sources_.table().for_each([&](const std::string&, const AgentHistory& h) { n += h.agents(); });
  return n;
}

}  // namespace roadcast::forecast

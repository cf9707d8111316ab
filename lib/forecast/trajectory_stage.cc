#include "forecast/trajectory_stage.h"

#include <cmath>

#include "forecast/history_admission.h"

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
  TrajectoryStageResult r;
  admit_and_run(sources_, source_id, frame, r, [&](AgentHistory& history) {
    if (shard_.count() > 1) std::erase_if(frame.agents, [&](const core::Agent& a) { return !shard_.owns(a.id); });
    update_history(history, frame, events_, source_id);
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
  if (!r.accepted) r.forecasts.clear();
  return r;
}

}  // namespace roadcast::forecast

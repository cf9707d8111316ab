#include "forecast/trajectory_stage.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "core/neighbour_grid.h"
#include "core/stamp.h"

namespace roadcast::forecast {
namespace {

// Per agent of the frame, the tracks of the reach.count others nearest it of those closer than
// reach.radius_m (a grid search: O(agents) at road densities; the lists never outgrow the count,
// however crowded a frame).
NeighbourTracks neighbours_within(const AgentHistory& history, const core::Frame& frame, const NeighbourReach& reach) {
  std::vector<Eigen::Vector2d> positions;
  positions.reserve(frame.agents.size());
  for (const core::Agent& a : frame.agents) positions.emplace_back(a.x_m, a.y_m);
  std::vector<std::vector<std::pair<double, const Track*>>> nearest(frame.agents.size());
  auto offer = [&](std::size_t agent, double distance_m, const Track* track) {
    auto& kept = nearest[agent];
    if (kept.size() < reach.count) {
      kept.emplace_back(distance_m, track);
      return;
    }
    auto farthest = std::max_element(kept.begin(), kept.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    if (distance_m < farthest->first) *farthest = {distance_m, track};
  };
  core::NeighbourGrid(positions, reach.radius_m).for_each_pair_within(reach.radius_m, [&](int i, int j, double distance_m) {
    const auto* ti = history.track(frame.agents[static_cast<std::size_t>(i)].id);
    const auto* tj = history.track(frame.agents[static_cast<std::size_t>(j)].id);
    if (ti != nullptr && tj != nullptr) {
      offer(static_cast<std::size_t>(i), distance_m, tj);
      offer(static_cast<std::size_t>(j), distance_m, ti);
    }
    return true;
  });
  NeighbourTracks out(frame.agents.size());
  for (std::size_t k = 0; k < nearest.size(); ++k) {
    for (const auto& [distance_m, track] : nearest[k]) out[k].push_back(track);
  }
  return out;
}

}  // namespace

TrajectoryStage::TrajectoryStage(const config::TrajectoryServiceConfig& config, std::unique_ptr<TrajectoryPredictor> predictor,
                                 core::ServiceEventSink events, core::ReceiverClock clock)
    : sources_(
          config.validation(), config.sources(),
          [limits = AgentHistoryLimits{core::seconds_to_ns(config.history_s()), core::seconds_to_ns(config.step_s() * 0.5),
                                       core::seconds_to_ns(config.max_gap_s()), core::seconds_to_ns(config.forget_after_s()),
                                       config.sources().max_tracked_agents()}] { return AgentHistory(limits); },
          [](const AgentHistory& h) { return h.agents(); }, events, std::move(clock)),
      events_(std::move(events)),
      predictor_(std::move(predictor)),
      request_{core::seconds_to_ns(config.step_s()), config.horizon_steps(), static_cast<int>(config.published_modes())},
      shard_(config.shard_index(), config.shard_count()) {}

TrajectoryStageResult TrajectoryStage::process(const std::string& source_id, core::Frame& frame) {
  return sources_.run<std::vector<AgentForecast>>(source_id, frame, [&](AgentHistory& history, TrajectoryStageResult& r) {
    const NeighbourReach reach = predictor_->neighbour_reach();
    // Only this worker's agents are kept, unless the predictor reads the neighbours of each.
    if (shard_.count() > 1 && !reach.reads()) std::erase_if(frame.agents, [&](const core::Agent& a) { return !shard_.owns(a.id); });
    update_history(history, frame, events_, source_id);
    NeighbourTracks around = reach.reads() ? neighbours_within(history, frame, reach) : NeighbourTracks{};
    std::vector<const Track*> tracks;
    std::vector<core::AgentId> ids;
    std::vector<core::AgentClass> classes;
    NeighbourTracks neighbours;
    for (std::size_t k = 0; k < frame.agents.size(); ++k) {
      const core::AgentId id = frame.agents[k].id;
      const auto* track = history.track(id);
      if (track == nullptr || !shard_.owns(id)) continue;
      tracks.push_back(track);
      ids.push_back(id);
      classes.push_back(frame.agents[k].cls);
      if (!around.empty()) neighbours.push_back(std::move(around[k]));
    }
    TrajectoryRequest request = request_;
    request.classes = classes;
    auto predicted = predictor_->predict(tracks, request, neighbours);
    std::vector<AgentForecast>& forecasts = r.output.emplace();
    for (std::size_t k = 0; k < ids.size(); ++k) {
      if (predicted[k]) forecasts.push_back({ids[k], std::move(predicted[k]->modes), std::move(predicted[k]->method)});
    }
  });
}

}  // namespace roadcast::forecast

#include "inference/learned_behavior_stage.h"

#include <cmath>
#include <limits>

#include "behavior/behavior_features.h"
#include "core/stamp.h"
#include "forecast/track_sampling.h"

namespace roadcast::inference {

LearnedBehaviorStage::LearnedBehaviorStage(const config::BehaviorServiceConfig& config, BehaviorClassifierModel model, std::string method,
                                           core::ServiceEventSink events, core::ReceiverClock clock)
    : model_(std::move(model)),
      method_(std::move(method)),
      step_ns_(core::seconds_to_ns(model_.step_s())),
      sources_(
          config.validation(), config.sources(),
          // The window spans observed_steps - 1 steps; one more lets positions_on_step read back to its start.
          [limits = forecast::AgentHistoryLimits{model_.observed_steps() * step_ns_, step_ns_ / 2, core::seconds_to_ns(config.max_gap_s()),
                                                 core::seconds_to_ns(config.forget_after_s()), config.sources().max_tracked_agents()}] {
            return forecast::AgentHistory(limits);
          },
          [](const forecast::AgentHistory& h) { return h.agents(); }, events, std::move(clock)),
      events_(std::move(events)) {}

std::vector<behavior::AgentLabel> LearnedBehaviorStage::label(const core::Frame& frame, const forecast::AgentHistory& history) const {
  std::vector<behavior::ObservedTrack> tracks;
  std::vector<std::size_t> agent_of_track;
  for (std::size_t a = 0; a < frame.agents.size(); ++a) {
    const core::Agent& agent = frame.agents[a];
    const auto* track = history.track(agent.id);
    if (track == nullptr) continue;
    if (auto positions = forecast::positions_on_step(*track, model_.observed_steps(), step_ns_)) {
      tracks.push_back({agent.id, agent.cls, agent.length_m, std::move(*positions)});
      agent_of_track.push_back(a);
    }
  }
  std::vector<behavior::AgentLabel> labels;
  labels.reserve(frame.agents.size());
  for (const core::Agent& agent : frame.agents)
    labels.push_back({agent.id, behavior::BehaviorLabel::kUnknown, std::numeric_limits<double>::quiet_NaN()});
  if (tracks.empty()) return labels;
  behavior::FeatureGeometry geometry;
  geometry.step_s = model_.step_s();
  const Eigen::MatrixXd p = model_.probabilities(behavior::behavior_features(tracks, geometry));
  for (std::size_t t = 0; t < tracks.size(); ++t) labels[agent_of_track[t]].label = most_likely(p.col(static_cast<Eigen::Index>(t)));
  return labels;
}

LearnedBehaviorStage::Result LearnedBehaviorStage::process(const std::string& source_id, core::Frame& frame) {
  return sources_.run<std::vector<behavior::AgentLabel>>(source_id, frame, [&](forecast::AgentHistory& history, Result& r) {
    forecast::update_history(history, frame, events_, source_id);
    r.output = label(frame, history);
  });
}

}  // namespace roadcast::inference

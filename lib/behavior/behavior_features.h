// What the learned behavior classifier sees of one agent at the last frame of its observed
// window: how it drives against the traffic around it, never its absolute speed (a speed limit
// or a jam sets that, not the driver), so a model trained on one road carries to another.
//
// Every feature is computed in a frame that follows the road without a map: between two agents
// the mean of their headings (on an arc of constant curvature the chord between two agents of
// one lane lies along it), along a track the mean of its start and end headings. Agents are the
// same-direction traffic when their headings differ by less than 30 degrees.
//
// theta' (either reading) is not among them: beside these it added nothing (synthetic held-out
// weighted accuracy 0.917 without, 0.914 with, free flow; 0.956 and 0.955 dense) and alone it
// scored 0.46 / 0.38, as the rule does; docs/method.md, "Behavior". So the classifier needs rc/agents only.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "core/agent.h"
#include "core/scene.h"

namespace roadcast::behavior {

// One agent over the observed window, on the scene's step.
struct ObservedTrack {
  core::AgentId id = 0;
  core::AgentClass cls = core::AgentClass::kCar;
  double length_m = 0.0;         // 0 when the source gives none
  Eigen::Matrix2Xd positions_m;  // 2 x steps, oldest first; the last column is the frame in hand
};

struct FeatureGeometry {
  double step_s = 0.1;
  double neighbourhood_m = 10.0;    // the DGG's radius mu: who counts as a neighbour
  double flow_range_m = 100.0;      // how far the traffic flow and the leader are looked for
  double lane_half_width_m = 1.75;  // same lane: lateral offset below this
};

inline constexpr std::size_t kBehaviorFeatureCount = 18;
// In feature order; a model file names its inputs by these.
const std::array<std::string_view, kBehaviorFeatureCount>& behavior_feature_names();

// Features of every track among the others, one column each (kBehaviorFeatureCount rows; every
// track covers the same frames, steps >= 4; throws std::invalid_argument otherwise). Speeds
// relative to a reference are (own - reference) / max(reference, 1 m/s), clipped to +-2.
Eigen::MatrixXd behavior_features(const std::vector<ObservedTrack>& tracks, const FeatureGeometry& geometry);

// The agents seen on every one of the `steps` frames ending at grid index last_index (an agent
// with a gap in them is left out), in the last frame's order.
std::vector<ObservedTrack> observed_tracks(const core::Scene& scene, std::int64_t last_index, int steps);

}  // namespace roadcast::behavior

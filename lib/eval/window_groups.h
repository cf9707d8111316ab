// The test windows as roadcast-eval scores them apart: by the kind of road user (vehicles apart
// from pedestrians and cyclists, whose motion no lane guides) and by the place the recording was
// made (core::Scene::place: each INTERACTION location has its own map and its own traffic). A
// pooled score of a kind is the sum of its places' (TrajectoryScorer::merge), never a mean of means.
#pragma once

#include <string>
#include <vector>

#include "core/agent.h"
#include "core/scene.h"
#include "data/trajectory_window.h"

namespace roadcast::eval {

enum class RoadUsers { kVehicles, kPedestriansAndCyclists, kOthers };

RoadUsers road_users_of(core::AgentClass cls);
// "vehicles", "pedestrians and cyclists", "others".
std::string road_users_name(RoadUsers users);

struct WindowGroup {
  RoadUsers users = RoadUsers::kVehicles;
  std::string place;       // empty: the dataset names none
  std::size_t scenes = 0;  // of which it holds windows
  std::vector<data::TrajectoryWindow> windows;
};

// The scenes' windows in one group per kind and place that has any, ordered by kind, then place.
std::vector<WindowGroup> window_groups(const std::vector<core::Scene>& scenes, const data::WindowOptions& options);

}  // namespace roadcast::eval

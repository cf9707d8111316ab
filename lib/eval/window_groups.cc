#include "eval/window_groups.h"

#include <map>
#include <set>
#include <tuple>

namespace roadcast::eval {

RoadUsers road_users_of(core::AgentClass cls) {
  switch (cls) {
    case core::AgentClass::kCar:
    case core::AgentClass::kTruck:
      return RoadUsers::kVehicles;
    case core::AgentClass::kCyclist:
    case core::AgentClass::kPedestrian:
      return RoadUsers::kPedestriansAndCyclists;
    case core::AgentClass::kOther:
      break;
  }
  return RoadUsers::kOthers;
}

std::string road_users_name(RoadUsers users) {
  switch (users) {
    case RoadUsers::kVehicles:
      return "vehicles";
    case RoadUsers::kPedestriansAndCyclists:
      return "pedestrians and cyclists";
    case RoadUsers::kOthers:
      break;
  }
  return "others";
}

std::vector<WindowGroup> window_groups(const std::vector<core::Scene>& scenes, const data::WindowOptions& options) {
  using Key = std::tuple<RoadUsers, std::string>;
  std::map<Key, WindowGroup> groups;
  std::map<Key, std::set<const core::Scene*>> scenes_of;
  for (const core::Scene& s : scenes) {
    for (data::TrajectoryWindow& w : data::make_windows(s, options)) {
      const Key key{road_users_of(w.cls), s.place};
      WindowGroup& g = groups[key];
      g.users = std::get<0>(key);
      g.place = s.place;
      g.windows.push_back(std::move(w));
      scenes_of[key].insert(&s);
    }
  }
  std::vector<WindowGroup> out;
  for (auto& [key, g] : groups) {
    g.scenes = scenes_of[key].size();
    out.push_back(std::move(g));
  }
  return out;
}

}  // namespace roadcast::eval

#include "train/scene_lanes.h"

#include <fmt/format.h>

#include "data/synthetic_road_map.h"
#include "inference/trajectory_predictor_factory.h"
#include "map/lanelet_map.h"

namespace roadcast::train {
namespace {

inference::PlaceMaps maps_of(const config::TrainConfig& config) {
  const config::Stream1LanesConfig& lanes = config.stream1().lanes();
  if (!lanes.synthetic_road_map()) return inference::PlaceMaps(lanes.map(), ".");
  config::MapProjector local;
  local.set_type(config::MapProjector::LOCAL);
  const config::SyntheticConfig& synthetic = config.data().synthetic();
  return inference::PlaceMaps(std::make_shared<const lanes::MapLanes>(
      map::build_lanelet_map(map::parse_osm(data::synthetic_road_map_osm(synthetic), "the synthetic road"), map::MapProjector(local),
                             config::MapConfig().max_coordinate_m())));
}

}  // namespace

SceneLanes::SceneLanes(const config::TrainConfig& config, const std::vector<const std::vector<core::Scene>*>& scenes)
    : maps_(maps_of(config)) {
  const lanes::MapBasedParameters parameters = inference::map_based_parameters(config.stream1().lanes().map_based());
  for (const std::vector<core::Scene>* set : scenes) {
    maps_.load_for(*set, false);
    for (const core::Scene& s : *set) {
      const auto map = maps_.of(s.place);
      if (!map) {
        ++scenes_without_;
        continue;
      }
      const std::string place = maps_.one_map() ? std::string() : s.place;
      place_of_scene_[s.name] = place;
      by_place_.try_emplace(place, map, parameters);
    }
  }
}

const inference::Stream1Lanes* SceneLanes::of(const data::TrajectoryWindow& window) const {
  const auto place = place_of_scene_.find(window.scene);
  if (place == place_of_scene_.end()) return nullptr;
  return &by_place_.at(place->second);
}

std::string SceneLanes::summary() const {
  std::string places;
  for (const auto& [place, lanes] : by_place_) places += (places.empty() ? "" : ", ") + (place.empty() ? std::string("one map") : place);
  return fmt::format("maps of {} places ({}); {} scenes without one", by_place_.size(), places, scenes_without_);
}

}  // namespace roadcast::train

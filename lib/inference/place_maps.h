// The lanelet2 maps of the places recordings were made at, for what reads a map per place (the
// map-based method and stream 1's lanes in roadcast-eval and roadcast-train): with map.path a
// file, that map everywhere; with a folder, each place's map <folder>/<place>.osm (INTERACTION's
// maps/ folder, core::Scene::place its location).
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/scene.h"
#include "lanes/map_lanes.h"
#include "map_config.pb.h"

namespace roadcast::inference {

class PlaceMaps {
 public:
  // config_dir: what a relative map.path is taken from (the config file's folder). A file is
  // loaded here (runtime::ConfigError naming the file, element and why when it cannot be).
  PlaceMaps(const config::MapConfig& map, const std::string& config_dir);
  // One map everywhere, already loaded.
  explicit PlaceMaps(std::shared_ptr<const lanes::MapLanes> everywhere);
  // Loads the map of every scene's place not yet loaded. A place without a map file throws
  // std::runtime_error when `needed`, and is left out otherwise; so does a scene without a place
  // under a folder of maps.
  void load_for(const std::vector<core::Scene>& scenes, bool needed);
  // One map everywhere, under the place "".
  bool one_map() const { return one_map_; }
  const std::map<std::string, std::shared_ptr<const lanes::MapLanes>>& all() const { return at_; }
  // The map of a place; null where there is none.
  std::shared_ptr<const lanes::MapLanes> of(const std::string& place) const;

 private:
  config::MapConfig map_;
  std::string folder_;
  bool one_map_;
  std::map<std::string, std::shared_ptr<const lanes::MapLanes>> at_;
};

}  // namespace roadcast::inference

#include "inference/place_maps.h"

#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "inference/trajectory_predictor_factory.h"

namespace roadcast::inference {

PlaceMaps::PlaceMaps(const config::MapConfig& map, const std::string& config_dir)
    : map_(map), folder_((std::filesystem::path(config_dir) / map.path()).string()), one_map_(!std::filesystem::is_directory(folder_)) {
  if (one_map_) at_[""] = load_map_lanes(map_, config_dir);
}

PlaceMaps::PlaceMaps(std::shared_ptr<const lanes::MapLanes> everywhere) : one_map_(true) { at_[""] = std::move(everywhere); }

void PlaceMaps::load_for(const std::vector<core::Scene>& scenes, bool needed) {
  if (one_map_) return;
  for (const core::Scene& s : scenes) {
    if (at_.count(s.place) > 0) continue;
    if (s.place.empty()) {
      if (needed) throw std::runtime_error(fmt::format("{}: a folder of maps, but {} names no place", folder_, s.name));
      continue;
    }
    config::MapConfig place_map = map_;
    place_map.set_path((std::filesystem::path(folder_) / (s.place + ".osm")).string());
    if (!std::filesystem::exists(place_map.path())) {
      if (needed) throw std::runtime_error(fmt::format("{}: no map of place {} ({})", place_map.path(), s.place, s.name));
      continue;
    }
    spdlog::info("map of {}: {}", s.place, place_map.path());
    at_[s.place] = load_map_lanes(place_map, ".");
  }
}

std::shared_ptr<const lanes::MapLanes> PlaceMaps::of(const std::string& place) const {
  const auto it = at_.find(one_map_ ? std::string() : place);
  return it == at_.end() ? nullptr : it->second;
}

}  // namespace roadcast::inference

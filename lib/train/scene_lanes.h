// Stream 1's lanes for training windows: each window's from the map of its recording's place
// (inference/place_maps.h), made as the served model makes them (inference/stream1_lanes.h).
#pragma once

#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/scene.h"
#include "inference/place_maps.h"
#include "inference/stream1_lanes.h"
#include "train/stream1_sample.h"
#include "train_config.pb.h"

namespace roadcast::train {

class SceneLanes {
 public:
  // Loads the map of every scene's place (stream1.lanes.map: a file, or a folder of <place>.osm,
  // relative to where the program runs; or the synthetic road's, from data.synthetic); a place
  // without one trains with empty lanes.
  SceneLanes(const config::TrainConfig& config, const std::vector<const std::vector<core::Scene>*>& scenes);
  // The lanes of a window, by its scene; null where its place has no map.
  const inference::Stream1Lanes* of(const data::TrajectoryWindow& window) const;
  WindowLanes by_window() const {
    return [this](const data::TrajectoryWindow& w) { return of(w); };
  }
  // "maps of N places (a, b, ...); M scenes without one"
  std::string summary() const;

 private:
  inference::PlaceMaps maps_;
  std::map<std::string, inference::Stream1Lanes> by_place_;
  std::unordered_map<std::string, std::string> place_of_scene_;
  std::size_t scenes_without_ = 0;
};

}  // namespace roadcast::train

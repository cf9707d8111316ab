// A lanelet2 map made ready for forecasting: the lane graph, its spatial index and each lanelet's
// centerline and bounds as arc-length paths, built once when a service loads its map and shared,
// read-only, by every forecast after.
#pragma once

#include <vector>

#include "lanes/arc_path.h"
#include "map/lanelet_index.h"
#include "map/lanelet_map.h"

namespace roadcast::lanes {

struct MapLanes {
  explicit MapLanes(map::LaneletMap lanelet_map);

  map::LaneletMap map;
  map::LaneletIndex index;
  std::vector<ArcPath> centerlines, left_bounds, right_bounds;  // one per lanelet of map, in its order
};

}  // namespace roadcast::lanes

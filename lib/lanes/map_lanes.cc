#include "lanes/map_lanes.h"

#include <utility>

namespace roadcast::lanes {

MapLanes::MapLanes(map::LaneletMap lanelet_map) : map(std::move(lanelet_map)), index(map) {
  for (const map::Lanelet& l : map.lanelets) {
    centerlines.emplace_back(l.centerline);
    left_bounds.emplace_back(l.left);
    right_bounds.emplace_back(l.right);
  }
}

}  // namespace roadcast::lanes

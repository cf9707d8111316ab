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

  // How far the lanelet's left and right bounds lie from its centerline at s along it.
  struct HalfWidths {
    double left_m = 0.0, right_m = 0.0;
  };
  HalfWidths half_widths_m(std::size_t lanelet, double s_m) const;

  map::LaneletMap map;
  map::LaneletIndex index;
  std::vector<ArcPath> centerlines, left_bounds, right_bounds;  // one per lanelet of map, in its order
  // Per lanelet, the widest its bounds are from its centerline (at the centerline's points): a
  // lane's path need look up the bounds where it is only when this is wider than a lane.
  std::vector<double> max_half_width_m;
};

}  // namespace roadcast::lanes

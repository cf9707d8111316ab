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
  // The same at a point of the centerline's segment, `fraction` of the way along it: between
  // the half widths at its two ends, worked out when the map is loaded, so cheap enough for every
  // step of a path, and continuous from a lanelet into its successor, whose bounds start where
  // its own end.
  HalfWidths half_widths_on_m(std::size_t lanelet, std::size_t segment, double fraction) const {
    const HalfWidths &a = point_half_widths_m[lanelet][segment], &b = point_half_widths_m[lanelet][segment + 1];
    return {a.left_m + fraction * (b.left_m - a.left_m), a.right_m + fraction * (b.right_m - a.right_m)};
  }

  map::LaneletMap map;
  map::LaneletIndex index;
  std::vector<ArcPath> centerlines, left_bounds, right_bounds;  // one per lanelet of map, in its order
  // Per lanelet, the widest and the narrowest its bounds are from its centerline (at the
  // centerline's points): a path keeps the agent's offset only in a lanelet wider than a lane, and
  // is held inside the bounds only where they come near enough to reach it.
  std::vector<double> max_half_width_m;
  std::vector<double> min_half_width_m;
  std::vector<std::vector<HalfWidths>> point_half_widths_m;  // per lanelet, at each point of its centerline path
};

}  // namespace roadcast::lanes

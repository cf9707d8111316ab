#include "lanes/map_lanes.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "lanes/fine_centerline.h"

namespace roadcast::lanes {

MapLanes::MapLanes(map::LaneletMap lanelet_map) : map(std::move(lanelet_map)), index(map) {
  for (const map::Lanelet& l : map.lanelets) {
    // The map's centerline where it gives one, else Autoware's fine one (lanes/fine_centerline.h).
    map::Polyline fine = l.centerline_tagged ? map::Polyline{} : fine_centerline(l.left, l.right);
    centerlines.emplace_back(fine.empty() ? l.centerline : fine);
    left_bounds.emplace_back(l.left);
    right_bounds.emplace_back(l.right);
    std::vector<HalfWidths> widths;
    if (!left_bounds.back().empty() && !right_bounds.back().empty()) {
      for (const map::Point2& p : centerlines.back().points()) {
        widths.push_back({std::abs(left_bounds.back().project(p).d_m), std::abs(right_bounds.back().project(p).d_m)});
      }
    } else {
      widths.resize(centerlines.back().points().size());
    }
    // The widest and narrowest either bound comes, from the same points the paths follow.
    double narrowest = widths.empty() ? 0.0 : std::numeric_limits<double>::infinity(), widest = 0.0;
    for (const HalfWidths& w : widths) {
      narrowest = std::min({narrowest, w.left_m, w.right_m});
      widest = std::max({widest, w.left_m, w.right_m});
    }
    min_half_width_m.push_back(narrowest);
    max_half_width_m.push_back(widest);
    point_half_widths_m.push_back(std::move(widths));
  }
}

MapLanes::HalfWidths MapLanes::half_widths_m(std::size_t lanelet, double s_m) const {
  const map::Point2 on_center = centerlines[lanelet].point_at(s_m, 0.0);
  return {std::abs(left_bounds[lanelet].project(on_center).d_m), std::abs(right_bounds[lanelet].project(on_center).d_m)};
}

}  // namespace roadcast::lanes

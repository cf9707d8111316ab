// The reference line the map-based method follows in a lanelet whose map gives no centerline, as
// Autoware's map loader makes it for its prediction and planning (its "fine centerline"): both
// bounds resampled at the same fractions of their lengths, every resolution_m or closer, and the
// midpoints of the pairs. lanelet2's own rule (map/centerline.h) joins the bounds' points
// alternately: where a lanelet narrows or turns, as a roundabout's entry does, its midpoints
// zig-zag by up to half the lanelet's width.
#pragma once

#include "map/polyline.h"

namespace roadcast::lanes {

// Empty when either bound has fewer than two points.
map::Polyline fine_centerline(const map::Polyline& left, const map::Polyline& right, double resolution_m = 5.0);

}  // namespace roadcast::lanes

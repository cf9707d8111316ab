#include "map/centerline.h"

namespace roadcast::map {

namespace {

Point2 midpoint(const Point2& a, const Point2& b) { return {(a[0] + b[0]) / 2.0, (a[1] + b[1]) / 2.0}; }

}  // namespace

Polyline centerline_of(const Polyline& left, const Polyline& right) {
  Polyline center;
  if (left.empty() || right.empty()) return center;
  std::size_t l = 0, r = 0;
  center.push_back(midpoint(left[l], right[r]));
  // A lanelet closed at its start (both bounds from one point) steps along the left first.
  if (left.size() > 1 && left[0] == right[0]) ++l;
  while (l + 1 < left.size() || r + 1 < right.size()) {
    const bool left_can = l + 1 < left.size(), right_can = r + 1 < right.size();
    const double left_gap = left_can ? distance_m(left[l + 1], right[r]) : 0.0;
    const double right_gap = right_can ? distance_m(left[l], right[r + 1]) : 0.0;
    if (left_can && (!right_can || left_gap <= right_gap)) {
      ++l;
    } else {
      ++r;
    }
    center.push_back(midpoint(left[l], right[r]));
  }
  if (center.size() == 1) center.push_back(midpoint(left.back(), right.back()));
  return center;
}

}  // namespace roadcast::map

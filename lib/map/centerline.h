// A lanelet's centerline where its map gives none, by lanelet2's rule: from the midpoint of the two
// bounds' first points, step along whichever bound's next point is nearer the other bound's current
// point, and take the midpoint of each pair so joined, ending at the midpoint of the last points.
// lanelet2 also skips a candidate whose joining segment would cross a bound; on the shared maps'
// lanelets (bounds of a few to a few dozen points that do not cross) the rule without that check
// joins the same pairs.
#pragma once

#include "map/polyline.h"

namespace roadcast::map {

// Empty when either bound is.
Polyline centerline_of(const Polyline& left, const Polyline& right);

}  // namespace roadcast::map

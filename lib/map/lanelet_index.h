// Which lanelets are near a point: an R-tree (Boost.Geometry's, as lanelet2 keeps one) of the
// lanelets' bounding boxes, then each candidate's distance to its outline (its left bound, then its
// right bound back), 0 inside.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "map/lanelet_map.h"

namespace roadcast::map {

struct NearLanelet {
  std::size_t lanelet = 0;  // index in LaneletMap::lanelets
  double distance_m = 0.0;  // to its outline; 0 inside
};

class LaneletIndex {
 public:
  // Keeps no reference to the map.
  explicit LaneletIndex(const LaneletMap& map);
  ~LaneletIndex();
  LaneletIndex(LaneletIndex&&) noexcept;
  LaneletIndex& operator=(LaneletIndex&&) noexcept;

  // The lanelets within radius_m of p, nearest first.
  std::vector<NearLanelet> near(const Point2& p, double radius_m) const;
  // The parts of near(), for a caller that filters before it measures: the lanelets whose bounding
  // box comes within radius_m of p (in the tree's order; into `out`, whose storage it reuses),
  // and a lanelet's distance to p.
  void boxes_near(const Point2& p, double radius_m, std::vector<std::size_t>& out) const;
  double distance_m(std::size_t lanelet, const Point2& p) const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
};

}  // namespace roadcast::map

#include "map/lanelet_index.h"

#include <algorithm>
#include <utility>

#include <boost/geometry.hpp>
#include <boost/geometry/geometries/box.hpp>
#include <boost/geometry/geometries/point_xy.hpp>
#include <boost/geometry/geometries/polygon.hpp>
#include <boost/geometry/index/rtree.hpp>

namespace roadcast::map {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;

struct LaneletIndex::Tree {
  using Point = bg::model::d2::point_xy<double>;
  using Box = bg::model::box<Point>;
  using Outline = bg::model::polygon<Point, false, false>;  // counter-clockwise, open
  bgi::rtree<std::pair<Box, std::size_t>, bgi::rstar<16>> boxes;
  std::vector<Outline> outlines;
};

LaneletIndex::LaneletIndex(const LaneletMap& map) : tree_(std::make_unique<Tree>()) {
  std::vector<std::pair<Tree::Box, std::size_t>> entries;
  for (std::size_t i = 0; i < map.lanelets.size(); ++i) {
    const Lanelet& l = map.lanelets[i];
    Tree::Outline outline;
    // Right bound forward, then the left back: counter-clockwise with the left to the left.
    for (const Point2& p : l.right) outline.outer().emplace_back(p[0], p[1]);
    for (auto it = l.left.rbegin(); it != l.left.rend(); ++it) outline.outer().emplace_back((*it)[0], (*it)[1]);
    bg::correct(outline);
    entries.emplace_back(bg::return_envelope<Tree::Box>(outline), i);
    tree_->outlines.push_back(std::move(outline));
  }
  tree_->boxes = decltype(tree_->boxes)(entries.begin(), entries.end());
}

LaneletIndex::~LaneletIndex() = default;
LaneletIndex::LaneletIndex(LaneletIndex&&) noexcept = default;
LaneletIndex& LaneletIndex::operator=(LaneletIndex&&) noexcept = default;

void LaneletIndex::boxes_near(const Point2& p, double radius_m, std::vector<std::size_t>& out) const {
  const Tree::Box around(Tree::Point(p[0] - radius_m, p[1] - radius_m), Tree::Point(p[0] + radius_m, p[1] + radius_m));
  out.clear();
  for (auto it = tree_->boxes.qbegin(bgi::intersects(around)); it != tree_->boxes.qend(); ++it) out.push_back(it->second);
}

double LaneletIndex::distance_m(std::size_t lanelet, const Point2& p) const {
  return bg::distance(Tree::Point(p[0], p[1]), tree_->outlines[lanelet]);  // 0 inside: an outline is areal
}

std::vector<NearLanelet> LaneletIndex::near(const Point2& p, double radius_m) const {
  std::vector<NearLanelet> out;
  std::vector<std::size_t> boxes;
  boxes_near(p, radius_m, boxes);
  for (const std::size_t i : boxes) {
    const double d = distance_m(i, p);
    if (d <= radius_m) out.push_back({i, d});
  }
  std::sort(out.begin(), out.end(), [](const NearLanelet& a, const NearLanelet& b) {
    return a.distance_m < b.distance_m || (a.distance_m == b.distance_m && a.lanelet < b.lanelet);
  });
  return out;
}

}  // namespace roadcast::map

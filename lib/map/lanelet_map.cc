#include "map/lanelet_map.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <unordered_map>

#include "map/centerline.h"
#include "map/map_error.h"
#include "map/projector_info.h"

namespace roadcast::map {

namespace {

// Where a lane change across a bound may go, in the bound's own direction.
enum class LaneChange { kNone, kToLeft, kToRight, kBoth };

bool yes(const std::string& v) { return v == "yes" || v == "true"; }

LaneChange lane_change_of(const OsmTags& tags) {
  if (tags.count("lane_change") > 0) return yes(tag_of(tags, "lane_change")) ? LaneChange::kBoth : LaneChange::kNone;
  const bool has_left = tags.count("lane_change:left") > 0, has_right = tags.count("lane_change:right") > 0;
  if (has_left || has_right) {
    const bool left = yes(tag_of(tags, "lane_change:left")), right = yes(tag_of(tags, "lane_change:right"));
    return left && right ? LaneChange::kBoth : left ? LaneChange::kToLeft : right ? LaneChange::kToRight : LaneChange::kNone;
  }
  const std::string& type = tag_of(tags, "type");
  if (type != "line_thin" && type != "line_thick") return LaneChange::kNone;
  const std::string& subtype = tag_of(tags, "subtype");
  if (subtype == "dashed") return LaneChange::kBoth;
  if (subtype == "solid_dashed") return LaneChange::kToLeft;
  if (subtype == "dashed_solid") return LaneChange::kToRight;
  return LaneChange::kNone;
}

bool may_cross_to_left(LaneChange c, bool inverted) {
  return c == LaneChange::kBoth || c == (inverted ? LaneChange::kToRight : LaneChange::kToLeft);
}
bool may_cross_to_right(LaneChange c, bool inverted) {
  return c == LaneChange::kBoth || c == (inverted ? LaneChange::kToLeft : LaneChange::kToRight);
}

LaneletKind kind_of(const std::string& subtype) {
  if (subtype.empty() || subtype == "road" || subtype == "highway" || subtype == "play_street" || subtype == "emergency_lane" ||
      subtype == "bus_lane") {
    return LaneletKind::kRoad;
  }
  if (subtype == "crosswalk") return LaneletKind::kCrosswalk;
  if (subtype == "walkway") return LaneletKind::kWalkway;
  return LaneletKind::kOther;
}

// Positive left of the line (in its direction), negative right of it: the distance to its nearest
// segment, signed by the side of that segment the point is on.
double signed_distance_m(const Polyline& line, const Point2& p) {
  double best = std::numeric_limits<double>::infinity(), sign = 1.0;
  for (std::size_t i = 1; i < line.size(); ++i) {
    const Point2 &a = line[i - 1], &b = line[i];
    const double dx = b[0] - a[0], dy = b[1] - a[1], len2 = dx * dx + dy * dy;
    const double t = len2 > 0 ? std::clamp(((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2, 0.0, 1.0) : 0.0;
    const double d = std::hypot(p[0] - (a[0] + t * dx), p[1] - (a[1] + t * dy));
    if (d < best) {
      best = d;
      sign = dx * (p[1] - a[1]) - dy * (p[0] - a[0]) >= 0 ? 1.0 : -1.0;
    }
  }
  return sign * best;
}

Point2 middle_of(const Polyline& line) {
  if (line.size() > 2) return line[line.size() / 2];
  return {(line.front()[0] + line.back()[0]) / 2.0, (line.front()[1] + line.back()[1]) / 2.0};
}

// A speed limit's sign as Autoware and INTERACTION's maps write it: "25mph", "50kmh", "50 km/h",
// or a bare number in km/h.
std::optional<double> speed_limit_mps_of(const std::string& text) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  std::string unit = text.substr(used);
  unit.erase(std::remove(unit.begin(), unit.end(), ' '), unit.end());
  if (!(v > 0.0) || !std::isfinite(v)) return std::nullopt;
  if (unit == "mph") return v * 0.44704;
  if (unit.empty() || unit == "kmh" || unit == "km/h") return v / 3.6;
  return std::nullopt;
}

class Builder {
 public:
  Builder(const OsmDocument& doc, const MapProjector& projector, double max_coordinate_m)
      : doc_(doc), projector_(projector), max_coordinate_m_(max_coordinate_m) {}

  LaneletMap build() {
    LaneletMap map;
    map.origin = doc_.origin;
    std::unordered_map<OsmId, const OsmRelation*> relations;
    for (const OsmRelation& r : doc_.relations) relations[r.id] = &r;
    for (const OsmRelation& r : doc_.relations) {
      if (tag_of(r.tags, "type") == "lanelet") map.lanelets.push_back(lanelet_of(r, relations));
    }
    link(map);
    return map;
  }

 private:
  struct Bound {
    OsmId way = 0;
    bool inverted = false;
    Polyline points;
    std::vector<OsmId> nodes;
  };

  [[noreturn]] void fail(const OsmRelation& r, const std::string& why) const {
    throw MapError(doc_.where(r.line, "relation " + std::to_string(r.id)) + why);
  }

  const Point2& point_of(OsmId id, const OsmWay& way) {
    if (const auto it = projected_.find(id); it != projected_.end()) return it->second;
    const auto node = doc_.nodes.find(id);
    const std::string where_way = doc_.where(way.line, "way " + std::to_string(way.id));
    if (node == doc_.nodes.end()) throw MapError(where_way + "node " + std::to_string(id) + " is not in the map");
    const core::Expected<std::array<double, 2>> xy = projector_.project(node->second);
    const std::string where_node = doc_.where(node->second.line, "node " + std::to_string(id));
    if (!xy) throw MapError(where_node + xy.error());
    if (!(std::abs((*xy)[0]) <= max_coordinate_m_ && std::abs((*xy)[1]) <= max_coordinate_m_)) {
      throw MapError(where_node + "projected to (" + std::to_string((*xy)[0]) + ", " + std::to_string((*xy)[1]) +
                     ") m, beyond max_coordinate_m (" + std::to_string(max_coordinate_m_) +
                     "): the map does not fit its projector (its origin or grid)");
    }
    return projected_.emplace(id, *xy).first->second;
  }

  Bound bound_of(const OsmRelation& r, const std::string& role) {
    const auto member = std::find_if(r.members.begin(), r.members.end(), [&](const OsmMember& m) { return m.role == role; });
    if (member == r.members.end()) fail(r, "a lanelet without its " + role + " way");
    const auto way = doc_.ways.find(member->ref);
    if (member->type != "way" || way == doc_.ways.end())
      fail(r, "its " + role + " member " + std::to_string(member->ref) + " is no way of the map");
    if (way->second.nodes.size() < 2)
      throw MapError(doc_.where(way->second.line, "way " + std::to_string(way->first)) + "fewer than two nodes");
    Bound b;
    b.way = way->first;
    b.nodes = way->second.nodes;
    for (const OsmId id : b.nodes) b.points.push_back(point_of(id, way->second));
    return b;
  }

  static void invert(Bound& b) {
    b.inverted = !b.inverted;
    std::reverse(b.points.begin(), b.points.end());
    std::reverse(b.nodes.begin(), b.nodes.end());
  }

  std::optional<double> speed_limit_of(const OsmRelation& r, const std::unordered_map<OsmId, const OsmRelation*>& relations) const {
    if (const std::string& tagged = tag_of(r.tags, "speed_limit"); !tagged.empty()) {
      const auto limit = speed_limit_mps_of(tagged);
      if (!limit) fail(r, "speed_limit '" + tagged + "' is not a speed (km/h, or with mph or kmh)");
      return limit;
    }
    for (const OsmMember& m : r.members) {
      if (m.role != "regulatory_element") continue;
      const auto reg = relations.find(m.ref);
      if (reg == relations.end() || tag_of(reg->second->tags, "subtype") != "speed_limit") continue;
      const std::string& sign = tag_of(reg->second->tags, "sign_type");
      const auto limit = speed_limit_mps_of(sign);
      if (!limit) {
        throw MapError(doc_.where(reg->second->line, "relation " + std::to_string(m.ref)) + "sign_type '" + sign +
                       "' is not a speed limit");
      }
      return limit;
    }
    return std::nullopt;
  }

  Lanelet lanelet_of(const OsmRelation& r, const std::unordered_map<OsmId, const OsmRelation*>& relations) {
    Bound left = bound_of(r, "left"), right = bound_of(r, "right");
    // lanelet2's alignment: the left bound turned so that the right one lies to its right, then the
    // right one so that the left lies to its left.
    if (signed_distance_m(left.points, middle_of(right.points)) >= 0) invert(left);
    if (signed_distance_m(right.points, middle_of(left.points)) <= 0) invert(right);
    Lanelet l;
    l.id = r.id;
    l.subtype = tag_of(r.tags, "subtype");
    l.kind = kind_of(l.subtype);
    const bool has_centerline = std::any_of(r.members.begin(), r.members.end(), [](const OsmMember& m) { return m.role == "centerline"; });
    if (has_centerline) {
      Bound c = bound_of(r, "centerline");
      // In the lanelet's direction: from the start of its bounds.
      if (distance_m(c.points.back(), middle_of({left.points.front(), right.points.front()})) <
          distance_m(c.points.front(), middle_of({left.points.front(), right.points.front()}))) {
        invert(c);
      }
      l.centerline = std::move(c.points);
      l.centerline_tagged = true;
    } else {
      l.centerline = centerline_of(left.points, right.points);
    }
    l.length_m = length_m(l.centerline);
    l.speed_limit_mps = speed_limit_of(r, relations);
    l.left_front = left.nodes.front();
    l.left_back = left.nodes.back();
    l.right_front = right.nodes.front();
    l.right_back = right.nodes.back();
    bounds_.push_back({left.way, left.inverted, right.way, right.inverted});
    l.left = std::move(left.points);
    l.right = std::move(right.points);
    return l;
  }

  // Successors by the bounds' end nodes; neighbours by a shared bound of the same direction.
  void link(LaneletMap& map) const {
    std::map<std::pair<OsmId, OsmId>, std::vector<std::size_t>> starting_at;
    std::map<std::pair<OsmId, bool>, std::size_t> by_right_bound, by_left_bound;
    for (std::size_t i = 0; i < map.lanelets.size(); ++i) {
      const Lanelet& l = map.lanelets[i];
      starting_at[{l.left_front, l.right_front}].push_back(i);
      by_right_bound[{bounds_[i].right_way, bounds_[i].right_inverted}] = i;
      by_left_bound[{bounds_[i].left_way, bounds_[i].left_inverted}] = i;
    }
    for (std::size_t i = 0; i < map.lanelets.size(); ++i) {
      Lanelet& l = map.lanelets[i];
      if (const auto next = starting_at.find({l.left_back, l.right_back}); next != starting_at.end()) l.successors = next->second;
      const BoundWays& b = bounds_[i];
      if (const auto left = by_right_bound.find({b.left_way, b.left_inverted}); left != by_right_bound.end() && left->second != i) {
        l.left_neighbour = Neighbour{left->second, may_cross_to_left(lane_change_of(doc_.ways.at(b.left_way).tags), b.left_inverted)};
      }
      if (const auto right = by_left_bound.find({b.right_way, b.right_inverted}); right != by_left_bound.end() && right->second != i) {
        l.right_neighbour = Neighbour{right->second, may_cross_to_right(lane_change_of(doc_.ways.at(b.right_way).tags), b.right_inverted)};
      }
    }
  }

  struct BoundWays {
    OsmId left_way;
    bool left_inverted;
    OsmId right_way;
    bool right_inverted;
  };

  const OsmDocument& doc_;
  const MapProjector& projector_;
  double max_coordinate_m_;
  std::unordered_map<OsmId, Point2> projected_;
  std::vector<BoundWays> bounds_;  // one per lanelet built, in its order
};

}  // namespace

std::size_t LaneletMap::road_lanelets() const {
  return static_cast<std::size_t>(
      std::count_if(lanelets.begin(), lanelets.end(), [](const Lanelet& l) { return l.kind == LaneletKind::kRoad; }));
}

LaneletMap build_lanelet_map(const OsmDocument& doc, const MapProjector& projector, double max_coordinate_m) {
  return Builder(doc, projector, max_coordinate_m).build();
}

LaneletMap load_lanelet_map(const config::MapConfig& config, const std::string& base_dir) {
  const auto from_base = [&](const std::string& p) {
    const std::filesystem::path path(p);
    return (path.is_relative() ? std::filesystem::path(base_dir) / path : path).string();
  };
  if (!config.projector_info().empty() && config.has_projector()) {
    throw MapError(config.projector_info() + ": map.projector_info and map.projector both given: one says how to project the map");
  }
  const MapProjector projector(config.projector_info().empty() ? config.projector()
                                                               : read_projector_info(from_base(config.projector_info())));
  return build_lanelet_map(read_osm_file(from_base(config.path())), projector, config.max_coordinate_m());
}

}  // namespace roadcast::map

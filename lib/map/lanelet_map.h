// The lane graph of a lanelet2 map, as lanelet2 builds it: each lanelet with its two bounds (in the
// lanelet's direction: a bound a lanelet uses inverted is reversed), its centerline (the map's, or
// map/centerline.h's rule), its successors (the lanelets whose bounds start where both of its own
// end, by node), its left and right neighbours (the lanelet on the other side of a shared bound,
// the same way in the same direction) with whether the bound may be crossed, its speed limit where
// the map tags one, and whether it is a road, a crosswalk or a walkway.
//
// Lane changes follow lanelet2's traffic rules for vehicles: a bound's lane_change tag (yes / no)
// or lane_change:left / lane_change:right decide where present; else dashed line_thin or
// line_thick may be crossed both ways, solid_dashed only to the left and dashed_solid only to the
// right (of the bound's own direction), anything else not at all.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "map/map_projector.h"
#include "map/osm_document.h"
#include "map/polyline.h"
#include "map_config.pb.h"

namespace roadcast::map {

enum class LaneletKind : std::uint8_t { kRoad, kCrosswalk, kWalkway, kOther };

struct Neighbour {
  std::size_t lanelet = 0;           // index in LaneletMap::lanelets
  bool lane_change_allowed = false;  // from this lanelet into it
};

struct Lanelet {
  OsmId id = 0;
  LaneletKind kind = LaneletKind::kRoad;
  std::string subtype;
  Polyline left, right, centerline;  // in the lanelet's direction
  bool centerline_tagged = false;    // the map's own centerline, not the rule's
  double length_m = 0.0;             // of the centerline
  std::optional<double> speed_limit_mps;
  std::vector<std::size_t> successors;  // indices, in the map's order
  std::optional<Neighbour> left_neighbour, right_neighbour;
  // Bound ends by node (each bound's first and last node, in the lanelet's direction).
  OsmId left_front = 0, left_back = 0, right_front = 0, right_back = 0;
};

struct LaneletMap {
  std::string origin;  // the file
  std::vector<Lanelet> lanelets;

  std::size_t road_lanelets() const;
};

// Every lanelet relation of the document. Throws MapError with the file, line, element and why: a
// lanelet without a left or right way, a member or a node reference to what the file does not
// hold, a way of fewer than two nodes, a node that does not fit the projector or lands further than
// max_coordinate_m from the origin, a speed limit that is not one.
LaneletMap build_lanelet_map(const OsmDocument& doc, const MapProjector& projector, double max_coordinate_m);

// The config's map: its file (relative to base_dir when relative) read, projected and built.
LaneletMap load_lanelet_map(const config::MapConfig& config, const std::string& base_dir);

}  // namespace roadcast::map

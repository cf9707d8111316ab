#include "data/synthetic_road_map.h"

#include <cmath>
#include <cstdint>
#include <sstream>
#include <vector>

#include <pugixml.hpp>

#include "data/road_geometry.h"
#include "data/traffic_simulator.h"

namespace roadcast::data {
namespace {

class OsmWriter {
 public:
  OsmWriter() {
    osm_ = doc_.append_child("osm");
    osm_.append_attribute("version") = "0.6";
    osm_.append_attribute("generator") = "roadcast synthetic road";
  }

  std::int64_t node(double x_m, double y_m) {
    pugi::xml_node n = osm_.append_child("node");
    n.append_attribute("id") = ++last_id_;
    n.append_attribute("lat") = 0;
    n.append_attribute("lon") = 0;
    tag(n, "local_x", x_m);
    tag(n, "local_y", y_m);
    return last_id_;
  }
  std::int64_t way(const std::vector<std::int64_t>& nodes, const char* type, const char* subtype) {
    pugi::xml_node w = osm_.append_child("way");
    w.append_attribute("id") = ++last_id_;
    for (const std::int64_t n : nodes) w.append_child("nd").append_attribute("ref") = n;
    tag(w, "type", type);
    if (*subtype != '\0') tag(w, "subtype", subtype);
    return last_id_;
  }
  void lanelet(std::int64_t left, std::int64_t right, const char* subtype) {
    pugi::xml_node r = osm_.append_child("relation");
    r.append_attribute("id") = ++last_id_;
    member(r, left, "left");
    member(r, right, "right");
    tag(r, "type", "lanelet");
    tag(r, "subtype", subtype);
    tag(r, "location", "urban");
    tag(r, "one_way", "yes");
  }
  std::string text() const {
    std::ostringstream out;
    doc_.save(out, "  ");
    return out.str();
  }

 private:
  template <typename V>
  static void tag(pugi::xml_node n, const char* k, V v) {
    pugi::xml_node t = n.append_child("tag");
    t.append_attribute("k") = k;
    t.append_attribute("v") = v;
  }
  static void member(pugi::xml_node r, std::int64_t way, const char* role) {
    pugi::xml_node m = r.append_child("member");
    m.append_attribute("type") = "way";
    m.append_attribute("ref") = way;
    m.append_attribute("role") = role;
  }

  pugi::xml_document doc_;
  pugi::xml_node osm_;
  std::int64_t last_id_ = 0;
};

}  // namespace

std::string synthetic_road_map_osm(const config::SyntheticConfig& config, const RoadMapOptions& o) {
  const RoadGeometry road(config.road(), synthetic_road_length_m(config), config.lanes(), config.lane_width_m());
  // The boundaries from the right: the bike lane's outer edge, then each lane's right bound, then
  // the last lane's left bound.
  std::vector<double> boundary_d_m = {road.lane_centre_m(road.bike_lane()) - 0.5 * RoadGeometry::kBikeLaneWidthM};
  for (int lane = 0; lane <= road.lanes(); ++lane) boundary_d_m.push_back(lane * config.lane_width_m());
  const int lanelets = std::max(road.ring() ? 3 : 1, static_cast<int>(std::ceil(road.length_m() / o.lanelet_length_m)));
  const int points = std::max(1, static_cast<int>(std::ceil(road.length_m() / lanelets / o.max_point_spacing_m)));
  const double step_m = road.length_m() / (lanelets * points);

  // Nodes, then ways, then relations, as lanelet2 writes them. Per boundary, every point along the
  // road (a ring's last cut is its first).
  OsmWriter osm;
  const int along = lanelets * points + (road.ring() ? 0 : 1);
  std::vector<std::vector<std::int64_t>> node_of(boundary_d_m.size());
  for (std::size_t b = 0; b < boundary_d_m.size(); ++b) {
    for (int i = 0; i < along; ++i) {
      const WorldState p = road.to_world(i * step_m, boundary_d_m[b], 0, 0);
      node_of[b].push_back(osm.node(p.x_m, p.y_m));
    }
  }
  // Each boundary's ways, one per lanelet.
  std::vector<std::vector<std::int64_t>> way_of(boundary_d_m.size());
  const std::size_t last = boundary_d_m.size() - 1;
  for (std::size_t b = 0; b < boundary_d_m.size(); ++b) {
    const bool border = b == 0 || b == last;
    const bool between_lanes = b >= 2 && b < last;
    for (int k = 0; k < lanelets; ++k) {
      std::vector<std::int64_t> nodes;
      for (int i = k * points; i <= (k + 1) * points; ++i) nodes.push_back(node_of[b][static_cast<std::size_t>(i % along)]);
      way_of[b].push_back(border ? osm.way(nodes, "road_border", "") : osm.way(nodes, "line_thin", between_lanes ? "dashed" : "solid"));
    }
  }
  // The lanelets: the bike lane between boundaries 0 and 1, lane i between i + 1 and i + 2.
  for (std::size_t b = 0; b < last; ++b) {
    for (int k = 0; k < lanelets; ++k) {
      osm.lanelet(way_of[b + 1][static_cast<std::size_t>(k)], way_of[b][static_cast<std::size_t>(k)], b == 0 ? "bicycle_lane" : "road");
    }
  }
  return osm.text();
}

}  // namespace roadcast::data

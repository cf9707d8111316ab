// The lanelet2 map: OSM read with its lines for errors, every projector, the lane graph as
// lanelet2 builds it (bounds aligned, centerlines, successors, neighbours and the lane changes the
// bounds allow, speed limits, kinds), the spatial index; and, when ../shared/data has them,
// INTERACTION's maps, on which that dataset's tracks land.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include <GeographicLib/MGRS.hpp>
#include <GeographicLib/UTMUPS.hpp>
#include <gtest/gtest.h>

#include "data/dataset_reader.h"
#include "map/centerline.h"
#include "map/lanelet_index.h"
#include "map/lanelet_map.h"
#include "map/map_error.h"
#include "map/projector_info.h"
#include "osm_text.h"

namespace roadcast::map {
namespace {

namespace fs = std::filesystem;

config::MapProjector local_projector() {
  config::MapProjector p;
  p.set_type(config::MapProjector::LOCAL);
  return p;
}

LaneletMap build(const std::string& text, const config::MapProjector& projector = local_projector(), double max_coordinate_m = 1e5) {
  return build_lanelet_map(parse_osm(text, "lanes.osm"), MapProjector(projector), max_coordinate_m);
}

std::string error_of(const std::string& text, const config::MapProjector& projector = local_projector(), double max_coordinate_m = 1e5) {
  try {
    build(text, projector, max_coordinate_m);
  } catch (const MapError& e) {
    return e.what();
  }
  return "";
}

// Two lanes side by side, A then B on the right lane, C left of A across a dashed line, D right of
// B across a solid one, and a crosswalk. A's right bound is drawn backwards.
OsmText two_lane_road() {
  OsmText t;
  for (int i = 0; i < 3; ++i) {
    t.node(1 + i, 50.0 * i, 7.0).node(11 + i, 50.0 * i, 3.5).node(21 + i, 50.0 * i, 0.0).node(31 + i, 50.0 * i, -3.5);
  }
  t.node(41, 10, -10).node(42, 10, 10).node(43, 14, -10).node(44, 14, 10);
  t.way(100, {1, 2})
      .way(101, {11, 12}, "line_thin", "dashed")
      .way(102, {22, 21})
      .way(103, {12, 13})
      .way(104, {22, 23}, "line_thin", "solid");
  t.way(105, {32, 33}).way(106, {41, 42}, "pedestrian_marking", "").way(107, {43, 44}, "pedestrian_marking", "");
  t.lanelet(200, 101, 102, "road", "    <tag k=\"speed_limit\" v=\"50\"/>\n");                                    // A
  t.lanelet(201, 103, 104, "road", "    <member type=\"relation\" ref=\"300\" role=\"regulatory_element\"/>\n");  // B
  t.lanelet(202, 100, 101);                                                                                       // C
  t.lanelet(203, 104, 105);                                                                                       // D
  t.lanelet(204, 106, 107, "crosswalk");
  t.relation(
      "  <relation id=\"300\">\n    <tag k=\"type\" v=\"regulatory_element\"/>\n    <tag k=\"subtype\" v=\"speed_limit\"/>\n    <tag "
      "k=\"sign_type\" v=\"25mph\"/>\n  </relation>\n");
  return t;
}

TEST(LaneletMap, BuildsTheLaneGraphAsLanelet2Does) {
  const LaneletMap m = build(two_lane_road().str());
  ASSERT_EQ(m.lanelets.size(), 5u);
  EXPECT_EQ(m.road_lanelets(), 4u);
  const Lanelet &a = m.lanelets[0], &b = m.lanelets[1], &c = m.lanelets[2], &d = m.lanelets[3];
  EXPECT_EQ(a.right.front(), (Point2{0.0, 0.0})) << "the right bound drawn backwards is turned to the lanelet's direction";
  EXPECT_EQ(a.right.back(), (Point2{50.0, 0.0}));
  ASSERT_EQ(a.successors, std::vector<std::size_t>{1}) << "B starts where both of A's bounds end";
  EXPECT_TRUE(b.successors.empty());
  ASSERT_TRUE(a.left_neighbour);
  EXPECT_EQ(a.left_neighbour->lanelet, 2u);
  EXPECT_TRUE(a.left_neighbour->lane_change_allowed) << "across a dashed line";
  ASSERT_TRUE(c.right_neighbour);
  EXPECT_EQ(c.right_neighbour->lanelet, 0u);
  EXPECT_TRUE(c.right_neighbour->lane_change_allowed);
  ASSERT_TRUE(b.right_neighbour);
  EXPECT_EQ(b.right_neighbour->lanelet, 3u);
  EXPECT_FALSE(b.right_neighbour->lane_change_allowed) << "across a solid line";
  ASSERT_TRUE(d.left_neighbour);
  EXPECT_FALSE(d.left_neighbour->lane_change_allowed);
  EXPECT_FALSE(a.right_neighbour) << "no lanelet right of A";
  EXPECT_FALSE(b.left_neighbour) << "nothing left of B";
  ASSERT_GE(a.centerline.size(), 2u);
  for (const Point2& p : a.centerline) EXPECT_EQ(p[1], 1.75) << "midway between the bounds";
  EXPECT_EQ(a.centerline.front(), (Point2{0.0, 1.75}));
  EXPECT_EQ(a.centerline.back(), (Point2{50.0, 1.75}));
  EXPECT_DOUBLE_EQ(a.length_m, 50.0);
  ASSERT_TRUE(a.speed_limit_mps);
  EXPECT_NEAR(*a.speed_limit_mps, 50 / 3.6, 1e-12) << "Autoware's speed_limit tag, km/h";
  ASSERT_TRUE(b.speed_limit_mps);
  EXPECT_NEAR(*b.speed_limit_mps, 25 * 0.44704, 1e-12) << "a speed_limit regulatory element's sign";
  EXPECT_FALSE(c.speed_limit_mps);
  EXPECT_EQ(m.lanelets[4].kind, LaneletKind::kCrosswalk);
}

TEST(LaneletMap, TheBoundsTagsDecideWhereALaneMayBeChanged) {
  // C left of A across one way, tagged in turn; the way runs in the lanes' direction.
  const auto change = [](const std::string& type, const std::string& subtype, const std::string& extra, bool reversed) {
    OsmText t;
    t.node(1, 0, 7).node(2, 50, 7).node(11, 0, 3.5).node(12, 50, 3.5).node(21, 0, 0).node(22, 50, 0);
    t.way(100, {1, 2})
        .way(101, reversed ? std::vector<OsmId>{12, 11} : std::vector<OsmId>{11, 12}, type, subtype, extra)
        .way(102, {21, 22});
    t.lanelet(200, 101, 102).lanelet(202, 100, 101);
    const LaneletMap m = build(t.str());
    return std::make_pair(m.lanelets[0].left_neighbour.value().lane_change_allowed,
                          m.lanelets[1].right_neighbour.value().lane_change_allowed);
  };
  using P = std::pair<bool, bool>;  // (A to its left, C to its right)
  EXPECT_EQ(change("line_thin", "dashed", "", false), P(true, true));
  EXPECT_EQ(change("line_thick", "solid", "", false), P(false, false));
  EXPECT_EQ(change("line_thin", "solid_dashed", "", false), P(true, false)) << "solid_dashed: to the left only";
  EXPECT_EQ(change("line_thin", "dashed_solid", "", false), P(false, true));
  EXPECT_EQ(change("line_thin", "dashed_solid", "", true), P(true, false)) << "a way drawn the other way round turns its sides";
  EXPECT_EQ(change("virtual", "", "", false), P(false, false)) << "lanelet2's vehicles do not cross a virtual line";
  EXPECT_EQ(change("line_thin", "solid", "    <tag k=\"lane_change\" v=\"yes\"/>\n", false), P(true, true)) << "the tag decides";
  EXPECT_EQ(change("line_thin", "dashed", "    <tag k=\"lane_change\" v=\"no\"/>\n", false), P(false, false));
  EXPECT_EQ(change("line_thin", "solid", "    <tag k=\"lane_change:right\" v=\"yes\"/>\n", false), P(false, true));
}

TEST(LaneletMap, ACenterlineFollowsBothBoundsByLanelet2sRule) {
  // A bend: the left bound has more points than the right one.
  const Polyline left = {{0, 4}, {10, 4}, {20, 4}, {30, 4}}, right = {{0, 0}, {30, 0}};
  const Polyline c = centerline_of(left, right);
  ASSERT_GE(c.size(), 2u);
  EXPECT_EQ(c.front(), (Point2{0, 2}));
  EXPECT_EQ(c.back(), (Point2{30, 2}));
  for (const Point2& p : c) EXPECT_TRUE(p[1] > 0 && p[1] < 4) << "between the bounds: " << p[0] << ", " << p[1];
  EXPECT_TRUE(centerline_of({}, right).empty());
}

TEST(LaneletMap, WhatCannotBeUsedIsRefusedWithTheFileLineElementAndWhy) {
  OsmText missing_node = two_lane_road();
  missing_node.way(108, {1, 999});
  missing_node.lanelet(205, 108, 100);
  EXPECT_NE(error_of(missing_node.str()).find("way 108: node 999 is not in the map"), std::string::npos) << error_of(missing_node.str());
  EXPECT_EQ(error_of(missing_node.str()).rfind("lanes.osm:", 0), 0u);

  OsmText no_right = two_lane_road();
  no_right.relation(
      "  <relation id=\"206\">\n    <member type=\"way\" ref=\"100\" role=\"left\"/>\n    <tag k=\"type\" v=\"lanelet\"/>\n  "
      "</relation>\n");
  EXPECT_NE(error_of(no_right.str()).find("relation 206: a lanelet without its right way"), std::string::npos) << error_of(no_right.str());

  std::string not_xml = two_lane_road().str();
  not_xml.insert(not_xml.find("<way"), "<way id=\"1\"");
  const std::string xml_error = error_of(not_xml);
  EXPECT_NE(xml_error.find("lanes.osm:"), std::string::npos) << xml_error;
  EXPECT_NE(xml_error.find("not XML"), std::string::npos) << xml_error;

  std::string no_local = two_lane_road().str();
  no_local.replace(no_local.find("<tag k=\"local_x\""), std::string("<tag k=\"local_x\" v=\"0\"/>").size(), "");
  EXPECT_NE(error_of(no_local).find("node 1: no local_x tag"), std::string::npos) << error_of(no_local);

  EXPECT_NE(error_of(two_lane_road().str(), local_projector(), 60.0).find("beyond max_coordinate_m"), std::string::npos)
      << "a map that lands off its frame's origin does not fit its projector";

  OsmText bad_limit = two_lane_road();
  bad_limit.lanelet(207, 100, 101, "road", "    <tag k=\"speed_limit\" v=\"fast\"/>\n");
  EXPECT_NE(error_of(bad_limit.str()).find("relation 207: speed_limit 'fast' is not a speed"), std::string::npos);
}

// lanelet2's UtmProjector at origin (0, 0), as INTERACTION's maps are made: a node 0.009 degrees
// east of the origin on the equator lands 1,002 m east (the arc, times UTM's scale there).
TEST(MapProjector, UtmFromTheOriginAndMgrsWithinItsGridSquare) {
  OsmNode origin, east;
  east.lon_deg = 0.009;
  const MapProjector utm{config::MapProjector()};
  EXPECT_NEAR(utm.project(origin).value()[0], 0.0, 1e-6);
  const double arc_m = 6378137.0 * 0.009 * M_PI / 180.0;
  EXPECT_NEAR(utm.project(east).value()[0], arc_m, 0.003 * arc_m);
  EXPECT_NEAR(utm.project(east).value()[1], 0.0, 1e-6);

  OsmNode tokyo;
  tokyo.lat_deg = 35.6762;
  tokyo.lon_deg = 139.6503;
  int zone = 0;
  bool northp = true;
  double x = 0, y = 0;
  GeographicLib::UTMUPS::Forward(tokyo.lat_deg, tokyo.lon_deg, zone, northp, x, y);
  std::string grid;
  GeographicLib::MGRS::Forward(zone, northp, x, y, 0, grid);  // the node's own 100 km square
  config::MapProjector mgrs;
  mgrs.set_type(config::MapProjector::MGRS);
  mgrs.set_mgrs_grid(grid);
  const auto local = MapProjector(mgrs).project(tokyo).value();
  EXPECT_NEAR(local[0], std::fmod(x, 1e5), 1e-6) << grid;
  EXPECT_NEAR(local[1], std::fmod(y, 1e5), 1e-6) << grid;
  mgrs.set_mgrs_grid("54SUE12");
  EXPECT_THROW(MapProjector{mgrs}, MapError) << "a square, not a point in it";

  config::MapProjector tm;
  tm.set_type(config::MapProjector::TRANSVERSE_MERCATOR);
  tm.set_origin_latitude_deg(35.6762);
  tm.set_origin_longitude_deg(139.6503);
  EXPECT_NEAR(MapProjector(tm).project(tokyo).value()[0], 0.0, 1e-6);
  EXPECT_NEAR(MapProjector(tm).project(tokyo).value()[1], 0.0, 1e-6);
  OsmNode nowhere;
  nowhere.lat_deg = std::nan("");
  EXPECT_FALSE(utm.project(nowhere));
}

// Autoware's map_projector_info.yaml, each projector type it names; what does not fit is refused
// with the file, the line and why.
TEST(ProjectorInfo, AutowaresFourProjectorTypesAndTheirRefusals) {
  const fs::path dir = fs::temp_directory_path() / ("projector-info-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const auto read = [&](const std::string& text) {
    const fs::path p = dir / "map_projector_info.yaml";
    std::ofstream(p) << text;
    return read_projector_info(p.string());
  };
  const auto refusal = [&](const std::string& text) {
    try {
      read(text);
    } catch (const MapError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const config::MapProjector mgrs = read("projector_type: MGRS\nvertical_datum: WGS84\nmgrs_grid: 54SUE\n");
  EXPECT_EQ(mgrs.type(), config::MapProjector::MGRS);
  EXPECT_EQ(mgrs.mgrs_grid(), "54SUE");
  const config::MapProjector utm = read(
      "projector_type: LocalCartesianUTM\nvertical_datum: WGS84\nmap_origin:\n  latitude: 35.6762\n  longitude: 139.6503\n  altitude: "
      "0.0\n");
  EXPECT_EQ(utm.type(), config::MapProjector::UTM);
  EXPECT_DOUBLE_EQ(utm.origin_latitude_deg(), 35.6762);
  EXPECT_DOUBLE_EQ(utm.origin_longitude_deg(), 139.6503);
  const config::MapProjector tm = read("projector_type: TransverseMercator\nmap_origin: {latitude: -33.9, longitude: 18.4}\n");
  EXPECT_EQ(tm.type(), config::MapProjector::TRANSVERSE_MERCATOR);
  EXPECT_DOUBLE_EQ(tm.origin_longitude_deg(), 18.4);
  EXPECT_EQ(read("projector_type: Local\n").type(), config::MapProjector::LOCAL);
  EXPECT_EQ(read("projector_type: local\n").type(), config::MapProjector::LOCAL) << "as the loader's own example writes it";
  EXPECT_NE(refusal("projector_type: LocalCartesian\n").find("not supported"), std::string::npos);

  EXPECT_NE(refusal("projector_type: Mercator\n").find("map_projector_info.yaml:1: projector_type 'Mercator' is none of"),
            std::string::npos);
  EXPECT_NE(refusal("projector_type: MGRS\n").find("needs mgrs_grid"), std::string::npos);
  EXPECT_NE(refusal("projector_type: LocalCartesianUTM\n").find("needs map_origin"), std::string::npos);
  EXPECT_NE(refusal("projector_type: TransverseMercator\nmap_origin:\n  latitude: north\n  longitude: 1\n")
                .find("map_projector_info.yaml:3: map_origin.latitude 'north' is not a number"),
            std::string::npos);
  EXPECT_NE(refusal("vertical_datum: WGS84\n").find("no projector_type"), std::string::npos);
  EXPECT_NE(refusal("projector_type: [MGRS\n").find("not YAML"), std::string::npos);
  EXPECT_NE(refusal("- MGRS\n").find("not a mapping"), std::string::npos);
  EXPECT_THROW(read_projector_info((dir / "absent.yaml").string()), MapError);

  // A map read through its projector info, as through the same projector in the config.
  const fs::path osm = dir / "map.osm";
  std::ofstream(osm) << two_lane_road().str();
  std::ofstream(dir / "map_projector_info.yaml") << "projector_type: Local\n";
  config::MapConfig by_info;
  by_info.set_path("map.osm");
  by_info.set_projector_info("map_projector_info.yaml");
  config::MapConfig by_config;
  by_config.set_path("map.osm");
  by_config.mutable_projector()->set_type(config::MapProjector::LOCAL);
  const LaneletMap a = load_lanelet_map(by_info, dir.string()), b = load_lanelet_map(by_config, dir.string());
  ASSERT_EQ(a.lanelets.size(), b.lanelets.size());
  EXPECT_EQ(a.lanelets.front().centerline, b.lanelets.front().centerline);
  by_info.mutable_projector()->set_type(config::MapProjector::UTM);
  EXPECT_THROW(load_lanelet_map(by_info, dir.string()), MapError) << "one of the two, not both";
  fs::remove_all(dir);
}

TEST(LaneletIndex, FindsTheLaneletsNearAPointNearestFirst) {
  const LaneletMap m = build(two_lane_road().str());
  const LaneletIndex index(m);
  const std::vector<NearLanelet> on_a = index.near({25.0, 1.0}, 5.0);
  ASSERT_EQ(on_a.size(), 2u) << "A, and C beside it; B begins 25 m on";
  EXPECT_EQ(on_a[0].lanelet, 0u);
  EXPECT_EQ(on_a[0].distance_m, 0.0) << "inside A";
  EXPECT_NEAR(on_a[1].distance_m, 2.5, 1e-9) << "C's near edge, 2.5 m up";
  EXPECT_TRUE(index.near({25.0, 20.0}, 5.0).empty());
  const std::vector<NearLanelet> at_crossing = index.near({12.0, 1.0}, 0.1);
  ASSERT_EQ(at_crossing.size(), 2u) << "the crosswalk over A";
}

// INTERACTION's maps, projected as the dataset says (UTM at origin 0, 0), carry its tracks: nearly
// every car of a recording's first frames is on a road lanelet.
TEST(LaneletMap, InteractionsMapsCarryTheirTracks) {
  const fs::path root = fs::path(ROADCAST_SHARED_DATA) / "interaction";
  if (!fs::exists(root / "maps")) GTEST_SKIP() << "no " << root.string() << " on this machine";
  std::size_t maps = 0;
  for (const auto& e : fs::directory_iterator(root / "maps")) {
    const std::string location = e.path().stem().string();
    config::MapConfig c;
    c.set_path(e.path().string());
    const LaneletMap m = load_lanelet_map(c, ".");
    ++maps;
    EXPECT_GT(m.road_lanelets(), 10u) << location;
    std::size_t with_successor = 0;
    for (const Lanelet& l : m.lanelets) with_successor += !l.successors.empty();
    EXPECT_GT(with_successor, m.road_lanelets() / 2) << location << ": lanes join up";
    const LaneletIndex index(m);
    core::ReadReport report;
    const core::Scene scene =
        data::read_scene_file((root / "recorded_trackfiles" / location / "vehicle_tracks_000.csv").string(), std::nullopt, report);
    std::size_t cars = 0, on_road = 0;
    for (std::size_t f = 0; f < scene.frames.size() && f < 50; ++f) {
      for (const core::Agent& a : scene.frames[f].agents) {
        ++cars;
        for (const NearLanelet& n : index.near({a.x_m, a.y_m}, 0.5)) {
          if (m.lanelets[n.lanelet].kind == LaneletKind::kRoad) {
            ++on_road;
            break;
          }
        }
      }
    }
    ASSERT_GT(cars, 0u) << location;
    EXPECT_GT(static_cast<double>(on_road) / static_cast<double>(cars), 0.9) << location << ": " << on_road << " of " << cars;
    std::cout << location << ": " << m.lanelets.size() << " lanelets (" << m.road_lanelets() << " road), " << on_road << " of " << cars
              << " car positions on a road lanelet\n";
  }
  EXPECT_EQ(maps, 8u);
}

}  // namespace
}  // namespace roadcast::map

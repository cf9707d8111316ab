// roadcast-view's map: a lanelet2 map as one SceneUpdate entity, the roads' bounds (each shared
// bound once), their centerlines and the walkways' bounds as line lists in the map's metres.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "map/lanelet_map.h"
#include "osm_text.h"
#include "view/map_scene.h"

namespace roadcast::view {
namespace {

map::LaneletMap two_lanes_and_a_crosswalk() {
  map::OsmText t;
  // Two lanes from x 0 to 50 m (y 0 to 3.5 and 3.5 to 7 m) sharing way 11; the left bound has a
  // middle node. A crosswalk across them at x 20 to 24 m.
  t.node(1, 0, 0).node(2, 50, 0).node(3, 0, 3.5).node(4, 50, 3.5).node(5, 0, 7).node(6, 25, 7.25).node(7, 50, 7);
  t.node(8, 20, -1).node(9, 20, 8).node(10, 24, -1).node(11, 24, 8);
  t.way(10, {1, 2}).way(11, {3, 4}, "line_thin", "dashed").way(12, {5, 6, 7});
  t.way(13, {8, 9}, "pedestrian_marking", "").way(14, {10, 11}, "pedestrian_marking", "");
  t.lanelet(20, 11, 10).lanelet(21, 12, 11).lanelet(22, 13, 14, "crosswalk");
  config::MapProjector local;
  local.set_type(config::MapProjector::LOCAL);
  return map::build_lanelet_map(map::parse_osm(t.str(), "/maps/two_lanes.osm"), map::MapProjector(local), 1e5);
}

TEST(MapScene, TheLaneletsBoundsOnceTheirCenterlinesAndTheCrosswalks) {
  const auto u = nlohmann::json::parse(map_scene_update(two_lanes_and_a_crosswalk()));
  EXPECT_TRUE(u["deletions"].empty());
  ASSERT_EQ(u["entities"].size(), 1u);
  const auto& e = u["entities"][0];
  EXPECT_EQ(e["id"], kMapEntityId);
  EXPECT_EQ(e["frame_id"], "map");
  std::map<std::string, std::string> meta;
  for (const auto& kv : e["metadata"]) meta[kv["key"]] = kv["value"];
  EXPECT_EQ(meta["file"], "two_lanes.osm");
  EXPECT_EQ(meta["lanelets"], "3");
  EXPECT_EQ(meta["roads"], "2");
  EXPECT_EQ(meta["crosswalks_and_walkways"], "1");
  ASSERT_EQ(e["lines"].size(), 3u);
  for (const auto& line : e["lines"]) EXPECT_EQ(line["type"], 2);  // line lists
  // Road bounds: ways 10 and 11 of one segment, way 12 of two; the shared way 11 once.
  const auto& bounds = e["lines"][0]["points"];
  ASSERT_EQ(bounds.size(), 2u * (1 + 1 + 2));
  EXPECT_DOUBLE_EQ(bounds[4]["x"].get<double>(), 0.0);  // way 12, after ways 11 and 10
  EXPECT_DOUBLE_EQ(bounds[5]["y"].get<double>(), 7.25);
  // A centerline per road lanelet, each at least one segment, between its bounds.
  const auto& centerlines = e["lines"][1]["points"];
  ASSERT_GE(centerlines.size(), 4u);
  for (const auto& p : centerlines) {
    EXPECT_GT(p["y"].get<double>(), 0.0);
    EXPECT_LT(p["y"].get<double>(), 7.25);
  }
  // The crosswalk's two bounds.
  const auto& walks = e["lines"][2]["points"];
  ASSERT_EQ(walks.size(), 4u);
  EXPECT_DOUBLE_EQ(walks[0]["x"].get<double>(), 20.0);
  EXPECT_DOUBLE_EQ(walks[3]["y"].get<double>(), 8.0);
}

TEST(MapScene, AnEmptyMapIsAnEntityWithEmptyLines) {
  map::LaneletMap empty;
  empty.origin = "none.osm";
  const auto u = nlohmann::json::parse(map_scene_update(empty));
  const auto& e = u["entities"][0];
  ASSERT_EQ(e["lines"].size(), 3u);
  for (const auto& line : e["lines"]) EXPECT_TRUE(line["points"].empty());
}

}  // namespace
}  // namespace roadcast::view

// The synthetic road as a lanelet2 map: read back by RoadCast's own map reader, its lane graph is
// the road's (lanes cut into lanelets, each followed by the next, round the ring; a dashed bound
// between lanes that may be crossed, a solid one to the bike lane), and every agent the generator
// places lies in a lanelet of its kind: cars and trucks on roads, cyclists on the bike lane.
#include <gtest/gtest.h>

#include "data/synthetic_road_map.h"
#include "data/synthetic_scene.h"
#include "data/traffic_simulator.h"
#include "map/lanelet_index.h"
#include "map/lanelet_map.h"

namespace roadcast::data {
namespace {

map::LaneletMap read_back(const config::SyntheticConfig& c) {
  config::MapProjector local;
  local.set_type(config::MapProjector::LOCAL);
  return map::build_lanelet_map(map::parse_osm(synthetic_road_map_osm(c), "synthetic.osm"), map::MapProjector(local), 1e6);
}

config::SyntheticConfig ring_of(int agents) {
  config::SyntheticConfig c;
  c.set_agents(agents);
  c.set_duration_s(20);
  return c;
}

TEST(SyntheticRoadMap, TheRingsLanesAreLaneletsEachFollowedByTheNextRoundTheRing) {
  const config::SyntheticConfig c = ring_of(40);
  const map::LaneletMap m = read_back(c);
  const double length_m = synthetic_road_length_m(c);
  const auto per_lane = static_cast<std::size_t>(std::ceil(length_m / 50.0));
  ASSERT_EQ(m.lanelets.size(), (c.lanes() + 1u) * per_lane);  // and the bike lane
  EXPECT_EQ(m.road_lanelets(), c.lanes() * per_lane);
  double road_length_m = 0;
  for (const map::Lanelet& l : m.lanelets) {
    ASSERT_EQ(l.successors.size(), 1u) << l.id;
    EXPECT_EQ(m.lanelets[l.successors[0]].subtype, l.subtype);
    if (l.kind != map::LaneletKind::kRoad) {
      EXPECT_EQ(l.subtype, "bicycle_lane");
      EXPECT_FALSE(l.right_neighbour.has_value());
      ASSERT_TRUE(l.left_neighbour.has_value());
      EXPECT_FALSE(l.left_neighbour->lane_change_allowed);  // a solid line to lane 0
      continue;
    }
    road_length_m += l.length_m;
    // Lane 0 has the bike lane on its right, across a solid line; the last lane has no left one.
    ASSERT_TRUE(l.right_neighbour.has_value());
    const bool lane0 = m.lanelets[l.right_neighbour->lanelet].kind != map::LaneletKind::kRoad;
    EXPECT_EQ(l.right_neighbour->lane_change_allowed, !lane0);
    if (l.left_neighbour) {
      EXPECT_TRUE(l.left_neighbour->lane_change_allowed);
    }
  }
  // Round the ring: each lane's centreline about its circumference (chords fall a little short).
  double centres_m = 0;
  for (int lane = 0; lane < c.lanes(); ++lane) {
    centres_m += 2 * M_PI * (length_m / (2 * M_PI) + (c.lanes() - lane - 0.5) * c.lane_width_m());
  }
  EXPECT_NEAR(road_length_m, centres_m, 1e-3 * centres_m);
}

TEST(SyntheticRoadMap, EveryAgentLiesInALaneletOfItsKind) {
  config::SyntheticConfig c = ring_of(60);
  c.set_cyclist_fraction(0.2);
  const map::LaneletMap m = read_back(c);
  const map::LaneletIndex index(m);
  std::size_t cars = 0, cyclists = 0;
  for (const core::Frame& f : generate_synthetic_scene(c).scene.frames) {
    for (const core::Agent& a : f.agents) {
      const auto near = index.near({a.x_m, a.y_m}, 1.0);
      ASSERT_FALSE(near.empty()) << "agent " << a.id << " at " << a.x_m << ", " << a.y_m;
      EXPECT_EQ(near[0].distance_m, 0.0) << "agent " << a.id;
      const bool on_road = m.lanelets[near[0].lanelet].kind == map::LaneletKind::kRoad;
      // An agent on a bound is in both lanelets: either is its own kind.
      const bool bike = a.cls == core::AgentClass::kCyclist;
      const bool in_its_kind = std::any_of(near.begin(), near.end(), [&](const map::NearLanelet& n) {
        return n.distance_m == 0.0 && (m.lanelets[n.lanelet].kind == map::LaneletKind::kRoad) != bike;
      });
      EXPECT_TRUE(in_its_kind) << "agent " << a.id << (on_road ? " on a road" : " on the bike lane");
      (bike ? cyclists : cars) += 1;
    }
  }
  EXPECT_GT(cars, 0u);
  EXPECT_GT(cyclists, 0u);
}

TEST(SyntheticRoadMap, AStraightRoadsLastLaneletsLeadNowhere) {
  config::SyntheticConfig c = ring_of(30);
  c.set_road(config::SyntheticConfig::STRAIGHT);
  c.set_road_length_m(400);
  const map::LaneletMap m = read_back(c);
  ASSERT_EQ(m.lanelets.size(), (c.lanes() + 1u) * 8u);
  std::size_t ends = 0;
  for (const map::Lanelet& l : m.lanelets) ends += l.successors.empty();
  EXPECT_EQ(ends, c.lanes() + 1u);
  EXPECT_DOUBLE_EQ(m.lanelets[1].left.front()[0], 50.0);  // along x, from 0
}

}  // namespace
}  // namespace roadcast::data

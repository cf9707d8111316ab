// Any bytes as a lanelet2 map file, read and built as a service loads its MapConfig.path
// (map::parse_osm, map::build_lanelet_map) under the projector the first byte picks (UTM at 0, 0;
// LOCAL; Transverse Mercator at 0, 0), then indexed and queried. A map RoadCast cannot use must be
// a MapError naming the file, never a crash; one it builds must hold together.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_check.h"
#include "map/lanelet_index.h"
#include "map/lanelet_map.h"
#include "map/map_error.h"

namespace {

bool finite(const roadcast::map::Polyline& line) {
  for (const auto& p : line) {
    if (!std::isfinite(p[0]) || !std::isfinite(p[1])) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace roadcast::map;
  if (size == 0) return 0;
  roadcast::config::MapProjector projector;
  constexpr roadcast::config::MapProjector::Type kTypes[] = {roadcast::config::MapProjector::UTM, roadcast::config::MapProjector::LOCAL,
                                                             roadcast::config::MapProjector::TRANSVERSE_MERCATOR};
  projector.set_type(kTypes[data[0] % 3]);
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  try {
    const LaneletMap map = build_lanelet_map(parse_osm(text, "fuzz.osm"), MapProjector(projector), 200000.0);
    for (const Lanelet& l : map.lanelets) {
      ROADCAST_FUZZ_CHECK(l.left.size() >= 2 && l.right.size() >= 2, "a lanelet bound of fewer than two points");
      ROADCAST_FUZZ_CHECK(finite(l.left) && finite(l.right) && finite(l.centerline), "a lanelet point not finite");
      ROADCAST_FUZZ_CHECK(l.centerline.size() >= 2 && std::isfinite(l.length_m) && l.length_m >= 0, "a lanelet without a centerline");
      for (std::size_t s : l.successors) ROADCAST_FUZZ_CHECK(s < map.lanelets.size(), "a successor outside the map");
      for (const auto* n : {&l.left_neighbour, &l.right_neighbour}) {
        ROADCAST_FUZZ_CHECK(!*n || (*n)->lanelet < map.lanelets.size(), "a neighbour outside the map");
      }
      ROADCAST_FUZZ_CHECK(!l.speed_limit_mps || (std::isfinite(*l.speed_limit_mps) && *l.speed_limit_mps > 0), "a speed limit not a speed");
    }
    const LaneletIndex index(map);
    for (const Lanelet& l : map.lanelets) {
      double previous = 0.0;
      for (const NearLanelet& n : index.near(l.centerline.front(), 5.0)) {
        ROADCAST_FUZZ_CHECK(
            n.lanelet < map.lanelets.size() && std::isfinite(n.distance_m) && n.distance_m >= previous && n.distance_m <= 5.0,
            "a near lanelet outside the map, the radius or the order");
        previous = n.distance_m;
      }
    }
  } catch (const MapError&) {
    // refused, with the file, the line and why
  }
  return 0;
}

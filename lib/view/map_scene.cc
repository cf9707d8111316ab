#include "view/map_scene.h"

#include <algorithm>
#include <filesystem>
#include <set>
#include <tuple>

#include "view/scene_primitives.h"

namespace roadcast::view {
namespace {

constexpr Color kRoadBoundColor{0.55, 0.58, 0.62, 0.9};
constexpr Color kCenterlineColor{0.35, 0.38, 0.45, 0.6};
constexpr Color kWalkBoundColor{0.85, 0.85, 0.80, 0.6};

// Each segment of the line as a pair of points of a line list.
void segments(JsonWriter& w, const map::Polyline& line) {
  for (std::size_t i = 1; i < line.size(); ++i) {
    write_line_point(w, line[i - 1][0], line[i - 1][1]);
    write_line_point(w, line[i][0], line[i][1]);
  }
}

bool walkable(const map::Lanelet& l) { return l.kind == map::LaneletKind::kCrosswalk || l.kind == map::LaneletKind::kWalkway; }

// The lanelets' bounds of one kind, each once: neighbours share a bound (the same way, maybe
// reversed), known by its end nodes and its points.
void bounds(JsonWriter& w, const map::LaneletMap& map, bool of_walkways) {
  std::set<std::tuple<map::OsmId, map::OsmId, std::size_t>> drawn;
  const auto once = [&](map::OsmId a, map::OsmId b, const map::Polyline& line) {
    if (drawn.emplace(std::min(a, b), std::max(a, b), line.size()).second) segments(w, line);
  };
  for (const map::Lanelet& l : map.lanelets) {
    if (walkable(l) != of_walkways) continue;
    once(l.left_front, l.left_back, l.left);
    once(l.right_front, l.right_back, l.right);
  }
}

}  // namespace

std::string map_scene_update(const map::LaneletMap& map, const SceneOptions& o) {
  std::size_t walkways = 0;
  for (const map::Lanelet& l : map.lanelets) walkways += walkable(l);
  JsonWriter w;
  w.begin_object().key("deletions").empty_array().key("entities").begin_array();
  begin_entity(w, kMapEntityId, 0, o.frame_id);
  write_key_value(w, "file", std::filesystem::path(map.origin).filename().string());
  write_key_value(w, "lanelets", std::to_string(map.lanelets.size()));
  write_key_value(w, "roads", std::to_string(map.road_lanelets()));
  write_key_value(w, "crosswalks_and_walkways", std::to_string(walkways));
  end_metadata(w);
  cubes_to_lines(w);
  begin_line(w, kLineList, 0.15);
  bounds(w, map, false);
  end_line(w, kRoadBoundColor);
  begin_line(w, kLineList, 0.05);
  for (const map::Lanelet& l : map.lanelets) {
    if (!walkable(l)) segments(w, l.centerline);
  }
  end_line(w, kCenterlineColor);
  begin_line(w, kLineList, 0.1);
  bounds(w, map, true);
  end_line(w, kWalkBoundColor);
  end_entity(w);
  w.end_array().end_object();
  return w.take();
}

}  // namespace roadcast::view

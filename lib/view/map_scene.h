// A lanelet2 map as one foxglove.SceneUpdate in its JSON encoding: what roadcast-view sends once to
// each client of its /roadcast/map channel, to be drawn under the agents. One entity, "map/lanelets":
// the roads' bounds as one line list (a bound two neighbours share drawn once), their centerlines
// as a fainter one, and the bounds of crosswalks and walkways as a third; its metadata names the
// file and counts the lanelets.
#pragma once

#include <string>

#include "map/lanelet_map.h"
#include "view/scene_update.h"

namespace roadcast::view {

inline constexpr const char* kMapEntityId = "map/lanelets";

std::string map_scene_update(const map::LaneletMap& map, const SceneOptions& options = {});

}  // namespace roadcast::view

// One frame of a source as Foxglove's foxglove.SceneUpdate in its JSON encoding: what roadcast-view
// sends on its Foxglove WebSocket channel and its own page draws. Each agent an entity
// "<source>/agent/<id>": a box coloured by its behavior label, each mode's mean path as a line
// strip (alpha by probability) and the most likely mode's 2σ ellipses at 1, 2 and 3 s; the DGG's
// edges one line list in the entity "<source>/frame", whose metadata says what the frame holds.
// Agents of the source's previous frame that are gone are deleted by id.
#pragma once

#include <string>
#include <vector>

#include "view/scene_assembly.h"

namespace roadcast::view {

struct SceneOptions {
  std::string frame_id = "map";
  double box_height_m = 1.5;
  int ellipse_points = 24;
  std::vector<double> ellipse_horizons_s = {1.0, 2.0, 3.0};
};

// The update's JSON text (view/json_writer.h: always whole, strings made UTF-8).
std::string scene_update(const ViewFrame& f, const SceneOptions& options = {});

}  // namespace roadcast::view

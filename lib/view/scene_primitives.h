// The parts of Foxglove's SceneUpdate in its JSON encoding that roadcast-view's scenes are made
// of (the frames' in view/scene_update.h, the map's in view/map_scene.h): times, colours, poses,
// lines and entities, written into a JsonWriter as they go.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

#include "view/json_writer.h"

namespace roadcast::view {

struct Color {
  double r, g, b, a;
};

// Foxglove's line types.
enum LineType { kLineStrip = 0, kLineLoop = 1, kLineList = 2 };

void write_time(JsonWriter& w, std::int64_t ns);  // a stamp before 1970 as 0: Foxglove's time is unsigned
void write_color(JsonWriter& w, const Color& c);
void write_point(JsonWriter& w, double x, double y, double z = 0.0);
// A point of a line (a path, an ellipse, an edge, a lane bound) to the millimetre: a 270-agent
// frame's text is 4.4 MB with every digit and 2.8 MB so; the agents' own poses stay exact.
void write_line_point(JsonWriter& w, double x, double y, double z = 0.0);
void write_pose(JsonWriter& w, double x, double y, double z, double yaw_rad);
void write_key_value(JsonWriter& w, std::string_view key, std::string_view value);

// A line's members up to its points, which the caller writes; end_line closes it.
void begin_line(JsonWriter& w, LineType type, double thickness_m);
void end_line(JsonWriter& w, const Color& c);

// An entity's members up to its metadata, which the caller writes (write_key_value); then its
// primitives: end_metadata leaves "cubes" to fill, cubes_to_lines leaves "lines" to fill, and
// end_entity closes it. Its lifetime is 0: it stays until replaced or deleted.
void begin_entity(JsonWriter& w, const std::string& id, std::int64_t stamp_ns, const std::string& frame_id);
void end_metadata(JsonWriter& w);
void cubes_to_lines(JsonWriter& w);
void end_entity(JsonWriter& w);

}  // namespace roadcast::view

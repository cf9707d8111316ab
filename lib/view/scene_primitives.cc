#include "view/scene_primitives.h"

#include <cmath>

namespace roadcast::view {

void write_time(JsonWriter& w, std::int64_t ns) {
  if (ns < 0) ns = 0;
  w.begin_object().key("sec").value(ns / 1'000'000'000).key("nsec").value(ns % 1'000'000'000).end_object();
}

void write_color(JsonWriter& w, const Color& c) {
  w.begin_object().key("r").value(c.r).key("g").value(c.g).key("b").value(c.b).key("a").value(c.a).end_object();
}

void write_point(JsonWriter& w, double x, double y, double z) {
  w.begin_object().key("x").value(x).key("y").value(y).key("z").value(z).end_object();
}

void write_line_point(JsonWriter& w, double x, double y, double z) {
  w.begin_object().key("x").value_mm(x).key("y").value_mm(y).key("z").value_mm(z).end_object();
}

void write_pose(JsonWriter& w, double x, double y, double z, double yaw_rad) {
  w.begin_object().key("position");
  write_point(w, x, y, z);
  w.key("orientation").begin_object().key("x").value(0.0).key("y").value(0.0);
  w.key("z").value(std::sin(yaw_rad / 2)).key("w").value(std::cos(yaw_rad / 2)).end_object();
  w.end_object();
}

void write_key_value(JsonWriter& w, std::string_view key, std::string_view value) {
  w.begin_object().key("key").value(key).key("value").value(value).end_object();
}

void begin_line(JsonWriter& w, LineType type, double thickness_m) {
  w.begin_object().key("type").value(static_cast<int>(type)).key("pose");
  write_pose(w, 0, 0, 0, 0);
  w.key("thickness").value(thickness_m).key("scale_invariant").value(false).key("points").begin_array();
}

void end_line(JsonWriter& w, const Color& c) {
  w.end_array().key("color");
  write_color(w, c);
  w.key("colors").empty_array().key("indices").empty_array().end_object();
}

void begin_entity(JsonWriter& w, const std::string& id, std::int64_t stamp_ns, const std::string& frame_id) {
  w.begin_object().key("timestamp");
  write_time(w, stamp_ns);
  w.key("frame_id").value(frame_id).key("id").value(id);
  w.key("lifetime").begin_object().key("sec").value(0).key("nsec").value(0).end_object();
  w.key("frame_locked").value(false).key("metadata").begin_array();
}

void end_metadata(JsonWriter& w) { w.end_array().key("arrows").empty_array().key("cubes").begin_array(); }

void cubes_to_lines(JsonWriter& w) { w.end_array().key("spheres").empty_array().key("cylinders").empty_array().key("lines").begin_array(); }

void end_entity(JsonWriter& w) {
  w.end_array().key("triangles").empty_array().key("texts").empty_array().key("models").empty_array().end_object();
}

}  // namespace roadcast::view

#include "map/projector_info.h"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "map/map_error.h"

namespace roadcast::map {
namespace {

[[noreturn]] void fail(const std::string& path, const YAML::Node& at, const std::string& why) {
  // yaml-cpp counts lines from 0; a missing key has no place in the file.
  const YAML::Mark mark = at.Mark();
  throw MapError(mark.line >= 0 ? fmt::format("{}:{}: {}", path, mark.line + 1, why) : fmt::format("{}: {}", path, why));
}

double degrees(const std::string& path, const YAML::Node& origin, const char* key, double limit) {
  const YAML::Node v = origin[key];
  if (!v || !v.IsScalar()) fail(path, origin, fmt::format("map_origin has no {}", key));
  double deg = 0.0;
  if (!YAML::convert<double>::decode(v, deg) || !(deg >= -limit && deg <= limit)) {
    fail(path, v, fmt::format("map_origin.{} '{}' is not a number of degrees within ±{}", key, v.Scalar(), limit));
  }
  return deg;
}

}  // namespace

config::MapProjector read_projector_info(const std::string& path) {
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw MapError(path + ": cannot open the map's projector info");
  } catch (const YAML::ParserException& e) {
    throw MapError(fmt::format("{}:{}: not YAML: {}", path, e.mark.line + 1, e.msg));
  }
  if (!doc.IsMap()) fail(path, doc, "the projector info is not a mapping of keys");
  const YAML::Node type = doc["projector_type"];
  if (!type || !type.IsScalar()) fail(path, doc, "no projector_type");
  config::MapProjector p;
  const std::string name = type.Scalar();
  const auto origin = [&] {
    const YAML::Node o = doc["map_origin"];
    if (!o || !o.IsMap()) fail(path, doc, fmt::format("projector_type {} needs map_origin with latitude and longitude", name));
    p.set_origin_latitude_deg(degrees(path, o, "latitude", 90.0));
    p.set_origin_longitude_deg(degrees(path, o, "longitude", 180.0));
  };
  if (name == "MGRS") {
    const YAML::Node grid = doc["mgrs_grid"];
    if (!grid || !grid.IsScalar() || grid.Scalar().empty()) fail(path, doc, "projector_type MGRS needs mgrs_grid (54SUE, say)");
    p.set_type(config::MapProjector::MGRS);
    p.set_mgrs_grid(grid.Scalar());
  } else if (name == "LocalCartesianUTM") {
    p.set_type(config::MapProjector::UTM);
    origin();
  } else if (name == "TransverseMercator") {
    p.set_type(config::MapProjector::TRANSVERSE_MERCATOR);
    origin();
  } else if (name == "Local" || name == "local") {  // the message's constant, and the loader's own example
    p.set_type(config::MapProjector::LOCAL);
  } else {
    fail(path, type,
         fmt::format("projector_type '{}' is none of MGRS, LocalCartesianUTM, TransverseMercator, Local (LocalCartesian is not supported)",
                     name));
  }
  return p;
}

}  // namespace roadcast::map

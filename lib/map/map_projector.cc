#include "map/map_projector.h"

#include <cmath>
#include <exception>

#include <GeographicLib/MGRS.hpp>
#include <GeographicLib/TransverseMercator.hpp>
#include <GeographicLib/UTMUPS.hpp>

#include "map/map_error.h"

namespace roadcast::map {

namespace {

using XY = std::array<double, 2>;

core::Expected<double> local_coordinate(const OsmNode& node, const std::string& key) {
  const std::string& text = tag_of(node.tags, key);
  if (text.empty()) return core::Unexpected{"no " + key + " tag (the LOCAL projector reads each node's local_x and local_y)"};
  std::size_t used = 0;
  try {
    const double v = std::stod(text, &used);
    if (used == text.size() && std::isfinite(v)) return v;
  } catch (const std::exception&) {
  }
  return core::Unexpected{key + " '" + text + "' is not a number"};
}

}  // namespace

MapProjector::MapProjector(const config::MapProjector& config) : type_(config.type()), origin_lon_deg_(config.origin_longitude_deg()) {
  using GeographicLib::UTMUPS;
  try {
    if (type_ == config::MapProjector::UTM) {
      double gamma = 0.0, k = 0.0;
      UTMUPS::Forward(config.origin_latitude_deg(), config.origin_longitude_deg(), zone_, northp_, offset_x_m_, offset_y_m_, gamma, k);
    } else if (type_ == config::MapProjector::MGRS) {
      int precision = 0;
      GeographicLib::MGRS::Reverse(config.mgrs_grid(), zone_, northp_, offset_x_m_, offset_y_m_, precision, false);
      if (precision != 0 || zone_ == UTMUPS::UPS) {
        throw MapError("projector.mgrs_grid '" + config.mgrs_grid() + "': not a UTM zone's 100 km grid square (as 54SUE)");
      }
    } else if (type_ == config::MapProjector::TRANSVERSE_MERCATOR) {
      double gamma = 0.0, k = 0.0;
      GeographicLib::TransverseMercator::UTM().Forward(origin_lon_deg_, config.origin_latitude_deg(), origin_lon_deg_, offset_x_m_,
                                                       offset_y_m_, gamma, k);
    }
  } catch (const GeographicLib::GeographicErr& e) {
    throw MapError("projector: " + std::string(e.what()));
  }
}

core::Expected<XY> MapProjector::project_geographic(double lat_deg, double lon_deg) const {
  if (!(std::abs(lat_deg) <= 90.0) || !(std::abs(lon_deg) <= 180.0)) {
    return core::Unexpected{"no latitude and longitude in range (lat " + std::to_string(lat_deg) + ", lon " + std::to_string(lon_deg) +
                            ")"};
  }
  using GeographicLib::UTMUPS;
  double x = 0.0, y = 0.0, gamma = 0.0, k = 0.0;
  try {
    if (type_ == config::MapProjector::TRANSVERSE_MERCATOR) {
      GeographicLib::TransverseMercator::UTM().Forward(origin_lon_deg_, lat_deg, lon_deg, x, y, gamma, k);
    } else {
      int zone = 0;
      bool northp = true;
      UTMUPS::Forward(lat_deg, lon_deg, zone, northp, x, y, gamma, k, zone_);
      // A node across the equator from the origin: its northing in the origin's hemisphere.
      if (northp != northp_) y += northp ? UTMUPS::UTMShift() : -UTMUPS::UTMShift();
    }
  } catch (const GeographicLib::GeographicErr& e) {
    return core::Unexpected{"outside the projection: " + std::string(e.what())};
  }
  return XY{x - offset_x_m_, y - offset_y_m_};
}

core::Expected<XY> MapProjector::project(const OsmNode& node) const {
  if (type_ == config::MapProjector::LOCAL) {
    const core::Expected<double> x = local_coordinate(node, "local_x");
    if (!x) return core::Unexpected{x.error()};
    const core::Expected<double> y = local_coordinate(node, "local_y");
    if (!y) return core::Unexpected{y.error()};
    return XY{*x, *y};
  }
  return project_geographic(node.lat_deg, node.lon_deg);
}

}  // namespace roadcast::map

// A map node's latitude and longitude as x and y in metres of the map frame, by the projector the
// config names (MapConfig.projector; proto/map_config.proto says what each type is), with
// GeographicLib's UTM, MGRS and Transverse Mercator.
#pragma once

#include <array>

#include "core/expected.h"
#include "map/osm_document.h"
#include "map_config.pb.h"

namespace roadcast::map {

class MapProjector {
 public:
  // Throws MapError for a projector that cannot be set up (an MGRS grid that is not one).
  explicit MapProjector(const config::MapProjector& config);
  // x (east) and y (north) in metres, or why the node does not fit (no or out-of-range latitude
  // and longitude, no local_x / local_y under LOCAL, a point outside the projection's range).
  core::Expected<std::array<double, 2>> project(const OsmNode& node) const;

 private:
  core::Expected<std::array<double, 2>> project_geographic(double lat_deg, double lon_deg) const;

  config::MapProjector::Type type_;
  double origin_lon_deg_ = 0.0;
  int zone_ = 0;             // UTM, MGRS: the zone every node is projected in
  bool northp_ = true;       // UTM, MGRS: the hemisphere of the origin (of the grid)
  double offset_x_m_ = 0.0;  // what is subtracted: the origin's (the grid square's corner's) coordinates
  double offset_y_m_ = 0.0;
};

}  // namespace roadcast::map

// Autoware's map_projector_info.yaml, the file its map loader reads beside the lanelet2 map to learn
// how the map's latitudes and longitudes become metres, as a MapProjector (proto/map_config.proto):
//
//   projector_type: MGRS                 # with mgrs_grid: 54SUE
//   projector_type: LocalCartesianUTM    # with map_origin: {latitude: .., longitude: ..}
//   projector_type: TransverseMercator   # with map_origin
//   projector_type: Local                # the nodes' local_x / local_y ("local" too)
//
// LocalCartesian, which the message also names, is refused: no MapProjector type is it.
// vertical_datum and map_origin.altitude are read past: RoadCast's map frame is planar. Read with
// yaml-cpp; what does not fit throws MapError naming the file, the line and why.
#pragma once

#include <string>

#include "map_config.pb.h"

namespace roadcast::map {

config::MapProjector read_projector_info(const std::string& path);

}  // namespace roadcast::map

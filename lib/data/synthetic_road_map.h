// The synthetic road as a lanelet2 map, so that what runs on the built-in default can run with a
// map (roadcast-view draws it; the map-based method follows its lanes). A .osm file as lanelet2
// writes one, in the LOCAL projector's metres (each node's local_x and local_y tags; lat and lon
// 0): every lane, and the bike lane to the right of lane 0, cut into lanelets of about
// lanelet_length_m, their bounds' points at most max_point_spacing_m apart. Neighbouring lanes
// share a dashed bound (a lane may be changed both ways), the bike lane's is solid, the outer edges
// are road borders. On a ring the last lanelet of each lane is followed by its first.
#pragma once

#include <string>

#include "synthetic_config.pb.h"

namespace roadcast::data {

struct RoadMapOptions {
  double lanelet_length_m = 50.0;
  double max_point_spacing_m = 5.0;
};

std::string synthetic_road_map_osm(const config::SyntheticConfig& config, const RoadMapOptions& options = {});

// What Autoware's map loader reads beside such a map: projector_type Local.
inline constexpr const char* kSyntheticRoadProjectorInfo = "projector_type: Local\n";

}  // namespace roadcast::data

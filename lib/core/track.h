// One agent's observations across a scene, in frame order.
#pragma once

#include <cstdint>
#include <map>
#include <vector>

#include "core/agent.h"
#include "core/scene.h"

namespace roadcast::core {

struct TrackPoint {
  std::int64_t frame_index = 0;
  std::int64_t stamp_ns = 0;
  Agent agent;
};

struct Track {
  AgentId id = 0;
  AgentClass cls = AgentClass::kCar;  // class at first sighting
  std::vector<TrackPoint> points;     // increasing frame_index; may skip indices (gaps)
};

std::map<AgentId, Track> build_tracks(const Scene& scene);

}  // namespace roadcast::core

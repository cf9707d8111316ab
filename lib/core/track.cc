#include "core/track.h"

namespace roadcast::core {

std::map<AgentId, Track> build_tracks(const Scene& scene) {
  std::map<AgentId, Track> tracks;
  for (const Frame& frame : scene.frames) {
    for (const Agent& agent : frame.agents) {
      Track& track = tracks[agent.id];
      if (track.points.empty()) {
        track.id = agent.id;
        track.cls = agent.cls;
      }
      track.points.push_back({frame.index, frame.stamp_ns, agent});
    }
  }
  return tracks;
}

}  // namespace roadcast::core

#include "data/synthetic_scene.h"

#include <cmath>

#include "core/stamp.h"
#include "data/traffic_simulator.h"

namespace roadcast::data {

SyntheticScene generate_synthetic_scene(const config::SyntheticConfig& config) {
  TrafficSimulator sim(config);
  SyntheticScene out;
  const auto step_ns = core::seconds_to_ns(config.step_s());
  out.scene.name = "synthetic-" + std::string(config.road() == config::SyntheticConfig::RING ? "ring" : "straight") + "-seed" +
                   std::to_string(config.seed());
  out.scene.step_ns = step_ns;
  const auto frames = static_cast<std::int64_t>(std::llround(config.duration_s() / config.step_s()));
  for (std::int64_t k = 0; k < frames; ++k) {
    core::Frame f = sim.frame(k * step_ns, static_cast<std::uint64_t>(k));
    f.index = k;
    out.scene.frames.push_back(std::move(f));
    sim.step();
  }
  // Only the agents the recording shows (on a straight road others came and went in warm-up).
  std::map<core::AgentId, DriverStyle> all(sim.styles().begin(), sim.styles().end());
  for (const core::Frame& f : out.scene.frames) {
    for (const core::Agent& a : f.agents) {
      if (out.styles.emplace(a.id, all.at(a.id)).second) out.scene.source_ids[a.id] = std::to_string(a.id);
    }
  }
  return out;
}

}  // namespace roadcast::data

// The built-in default scene: synthetic traffic recorded as a Scene, with each agent's true style.
#pragma once

#include <map>

#include "core/scene.h"
#include "data/driver_style.h"
#include "synthetic_config.pb.h"

namespace roadcast::data {

struct SyntheticScene {
  core::Scene scene;
  std::map<core::AgentId, DriverStyle> styles;
};

// Warms the traffic up, then records duration_s at step_s. Same config, same scene, bit for bit.
SyntheticScene generate_synthetic_scene(const config::SyntheticConfig& config);

}  // namespace roadcast::data

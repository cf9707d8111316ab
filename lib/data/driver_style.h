// Driver styles of the synthetic traffic: the ground truth of behavior that real data lacks.
#pragma once

#include <cstdint>

#include "synthetic_config.pb.h"

namespace roadcast::data {

enum class DriverStyle : std::uint8_t { kAggressive = 0, kNormal = 1, kConservative = 2 };

// The style's parameters: built-in defaults (below) overridden by whatever fields the config sets.
//   aggressive:   speed x1.25, headway 0.8 s, accel 2.0, decel 3.0, gap 1.5 m, politeness 0.1, threshold 0.1
//   normal:       the DriverStyleParameters defaults (x1.0, 1.5 s, 1.4, 2.0, 2.0 m, 0.3, 0.2)
//   conservative: speed x0.8, headway 2.2 s, accel 0.9, decel 1.5, gap 3.0 m, politeness 0.5, threshold 0.4
config::DriverStyleParameters style_parameters(DriverStyle s, const config::SyntheticConfig& config);

}  // namespace roadcast::data

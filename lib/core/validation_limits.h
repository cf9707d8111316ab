// ValidationLimits from their config message.
#pragma once

#include "core/frame_validator.h"
#include "validation_config.pb.h"

namespace roadcast::core {

ValidationLimits validation_limits(const config::ValidationConfig& config);
// The same, but a frame sent without agents passes, whatever reject_empty_frames says: for the
// Autoware stages, to which such a frame is a clear road that planning must hear of (it keeps
// the last objects it got).
ValidationLimits clear_road_limits(const config::ValidationConfig& config);

}  // namespace roadcast::core

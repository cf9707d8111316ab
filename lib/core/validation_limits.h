// ValidationLimits from their config message.
#pragma once

#include "core/frame_validator.h"
#include "validation_config.pb.h"

namespace roadcast::core {

ValidationLimits validation_limits(const config::ValidationConfig& config);

}  // namespace roadcast::core

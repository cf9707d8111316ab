// Stream 1's forecasts to and from rc/trajectory_forecast samples.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/agent_shard.h"
#include "core/expected.h"
#include "forecast/forecast_part.h"
#include "forecast/trajectory_stage.h"
#include "roadcast_dds/roadcast.h"

namespace roadcast::steps {

// Into `m`, reusing its storage: the service keeps one message for all frames, so that a frame's
// forecasts (270 agents x 30 steps) allocate nothing once the largest frame was seen.
void to_trajectory_message(const std::string& source_id, std::int64_t stamp_ns, std::uint64_t sequence, const std::string& method,
                           std::int64_t step_ns, const core::AgentShard& shard, const std::vector<forecast::AgentForecast>& forecasts,
                           ::roadcast_msgs::msg::TrajectoryForecast& m);
// An rc/trajectory_forecast sample as roadcast-autoware and roadcast-view join it, or the
// error when malformed: a mode whose sequences differ in length, a shard index not below its count.
core::Expected<forecast::ForecastPart> to_forecast_part(const ::roadcast_msgs::msg::TrajectoryForecast& m);

}  // namespace roadcast::steps

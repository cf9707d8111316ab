// One rc/trajectory_forecast sample as lib/ sees it: one trajectory worker's share (shard_index of
// shard_count) of a frame's forecasts, keyed by (source_id, stamp_ns, sequence). What the
// consumers that join a frame's shards (roadcast-autoware, roadcast-view) take in.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "forecast/trajectory_stage.h"

namespace roadcast::forecast {

struct ForecastPart {
  std::string source_id;
  std::int64_t stamp_ns = 0;
  std::uint64_t sequence = 0;
  std::int64_t step_ns = 0;
  std::uint32_t shard_index = 0;
  std::uint32_t shard_count = 1;
  std::vector<AgentForecast> agents;
};

}  // namespace roadcast::forecast

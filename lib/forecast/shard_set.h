// The trajectory forecasts of one frame as they come from the trajectory workers, one part each
// (shard_index of shard_count): each shard taken once, every part of one shard count and one
// step; complete when every shard is in. What roadcast-autoware and roadcast-view join per frame.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <vector>

#include "forecast/forecast_part.h"

namespace roadcast::forecast {

// Why a part of a frame was not taken; the frame's other parts are kept.
enum class PartRefusal { kNone, kShardCountDiffers, kStepDiffers, kDuplicate };

class ShardSet {
 public:
  // Takes `part.agents` when the part is accepted (kNone); leaves `part` as it was otherwise.
  PartRefusal add(ForecastPart& part);
  bool complete() const { return count_ != 0 && shards_.size() == count_; }
  std::uint32_t count() const { return count_; }  // 0: no shard in yet
  std::uint32_t in() const { return static_cast<std::uint32_t>(shards_.size()); }
  std::int64_t step_ns() const { return step_ns_; }
  std::size_t agents() const { return agents_; }
  // Every shard's forecasts, in shard order; the set is empty after.
  std::vector<AgentForecast> take();

 private:
  std::uint32_t count_ = 0;
  std::int64_t step_ns_ = 0;
  std::size_t agents_ = 0;
  std::map<std::uint32_t, std::vector<AgentForecast>> shards_;
};

}  // namespace roadcast::forecast

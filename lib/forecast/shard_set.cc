#include "forecast/shard_set.h"

#include <iterator>
#include <utility>

namespace roadcast::forecast {

PartRefusal ShardSet::add(ForecastPart& part) {
  if (count_ != 0 && count_ != part.shard_count) return PartRefusal::kShardCountDiffers;
  if (count_ != 0 && step_ns_ != part.step_ns) return PartRefusal::kStepDiffers;
  if (shards_.count(part.shard_index) != 0) return PartRefusal::kDuplicate;
  count_ = part.shard_count;
  step_ns_ = part.step_ns;
  agents_ += part.agents.size();
  shards_.emplace(part.shard_index, std::move(part.agents));
  return PartRefusal::kNone;
}

std::vector<AgentForecast> ShardSet::take() {
  std::vector<AgentForecast> out;
  out.reserve(agents_);
  for (auto& [index, agents] : shards_) std::move(agents.begin(), agents.end(), std::back_inserter(out));
  shards_.clear();
  agents_ = 0;
  return out;
}

}  // namespace roadcast::forecast

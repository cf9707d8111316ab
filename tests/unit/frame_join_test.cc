// The pieces every join of a frame's parts is made of: the recency order the bounded tables evict
// by, the frames waiting in it (bounded by count and by the receiver's clock), and the trajectory
// forecast shards of one frame.
#include <gtest/gtest.h>

#include <string>
#include <tuple>

#include "core/pending_frames.h"
#include "core/recency_map.h"
#include "forecast/shard_set.h"

namespace roadcast {
namespace {

std::string keys(const core::RecencyMap<std::string, int>& m) {
  std::string out;
  for (const auto& e : m) out += e.key;
  return out;
}

TEST(RecencyMap, KeepsTheOrderOfTouchOldestFirstAndFindsByKey) {
  core::RecencyMap<std::string, int> m;
  m.emplace_newest("a", 1);
  m.emplace_newest("b", 2);
  m.emplace_newest("c", 3);
  EXPECT_EQ(keys(m), "abc");
  m.touch(m.find("a"));
  EXPECT_EQ(keys(m), "bca");
  EXPECT_EQ(m.find("c")->value, 3);
  EXPECT_EQ(m.find("z"), m.end());
  const auto taken = m.take(m.find("c"));
  EXPECT_EQ(taken.key, "c");
  EXPECT_EQ(taken.value, 3);
  EXPECT_EQ(m.find("c"), m.end()) << "a key taken out is gone from the index too";
  m.erase(m.begin());
  EXPECT_EQ(keys(m), "a");
  m.emplace_newest("b", 4);  // again, after it was let go of
  EXPECT_EQ(m.find("b")->value, 4);
  EXPECT_EQ(m.size(), 2u);
}

struct Parts {
  int n = 0;
};
using Key = std::tuple<std::string, std::int64_t, std::uint64_t>;

TEST(PendingFrames, PastItsCountTheOldestArrivalIsLetGoOfWhateverTheStamps) {
  core::PendingFrames<Key, Parts> frames(2, 100);
  std::optional<core::PendingFrames<Key, Parts>::Entry> let_go;
  frames.entry({"s", 300, 1}, 0, let_go)->value.parts.n = 1;
  frames.entry({"s", 200, 2}, 1, let_go)->value.parts.n = 2;  // stamps going back
  EXPECT_FALSE(let_go);
  EXPECT_EQ(frames.entry({"s", 300, 1}, 2, let_go)->value.parts.n, 1) << "a frame waiting is found, not made";
  EXPECT_FALSE(let_go);
  frames.entry({"s", 100, 3}, 3, let_go);
  ASSERT_TRUE(let_go);
  EXPECT_EQ(std::get<2>(let_go->key), 1u) << "the first to arrive goes, not the lowest stamp";
  EXPECT_EQ(let_go->value.parts.n, 1);
  EXPECT_EQ(frames.size(), 2u);
}

TEST(PendingFrames, AFrameIsDueOnceMaxWaitHasPassedSinceItsFirstPart) {
  core::PendingFrames<Key, Parts> frames(8, 100);
  std::optional<core::PendingFrames<Key, Parts>::Entry> let_go;
  frames.entry({"s", 1, 1}, 0, let_go);
  frames.entry({"s", 2, 2}, 50, let_go);
  frames.touch(frames.find({"s", 1, 1}));  // moved in the order; its wait still runs from 0
  EXPECT_TRUE(frames.take_due(99).empty());
  auto due = frames.take_due(100);
  ASSERT_EQ(due.size(), 1u);
  EXPECT_EQ(std::get<2>(due[0].key), 1u);
  due = frames.take_due(150);
  ASSERT_EQ(due.size(), 1u);
  EXPECT_EQ(std::get<2>(due[0].key), 2u);
  EXPECT_TRUE(frames.empty());
}

forecast::ForecastPart shard(std::uint32_t index, std::uint32_t count, std::int64_t step_ns = 100) {
  forecast::ForecastPart p;
  p.shard_index = index;
  p.shard_count = count;
  p.step_ns = step_ns;
  forecast::AgentForecast a;
  a.id = 10 + index;
  p.agents = {a, a};
  return p;
}

TEST(ShardSet, TakesEachShardOnceOfOneCountAndStepAndHandsThemOutInShardOrder) {
  forecast::ShardSet set;
  EXPECT_FALSE(set.complete());
  auto second = shard(1, 2);
  EXPECT_EQ(set.add(second), forecast::PartRefusal::kNone);
  EXPECT_TRUE(second.agents.empty()) << "an accepted part's forecasts are taken";
  auto again = shard(1, 2);
  EXPECT_EQ(set.add(again), forecast::PartRefusal::kDuplicate);
  EXPECT_EQ(again.agents.size(), 2u) << "a refused part is left as it was";
  auto other_count = shard(0, 3);
  EXPECT_EQ(set.add(other_count), forecast::PartRefusal::kShardCountDiffers);
  auto other_step = shard(0, 2, 200);
  EXPECT_EQ(set.add(other_step), forecast::PartRefusal::kStepDiffers);
  EXPECT_FALSE(set.complete());
  auto first = shard(0, 2);
  EXPECT_EQ(set.add(first), forecast::PartRefusal::kNone);
  EXPECT_TRUE(set.complete());
  EXPECT_EQ(set.in(), 2u);
  EXPECT_EQ(set.agents(), 4u);
  const auto all = set.take();
  ASSERT_EQ(all.size(), 4u);
  EXPECT_EQ(all[0].id, 10u);
  EXPECT_EQ(all[3].id, 11u);
  EXPECT_EQ(set.agents(), 0u);
}

}  // namespace
}  // namespace roadcast

// core::SourceTable: state that follows its sources (restarts reset, idle sources evicted by the
// receiver's clock, least recently used evicted at the cap) with overflow-free stamp arithmetic;
// core::LatestPerSource: what waits for a stage, isolated per source.
#include <limits>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "core/latest_per_source.h"
#include "core/source_table.h"
#include "core/stamp.h"

namespace roadcast::core {
namespace {

constexpr std::int64_t kMin = std::numeric_limits<std::int64_t>::min();
constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
constexpr std::int64_t kSecond = 1'000'000'000;

// A table whose state counts the samples since the source (re)started, on a clock the test moves.
struct Harness {
  explicit Harness(config::SourceLimits limits = {})
      : table(
            limits, [] { return 0; },
            [this](ServiceEvent e, const std::string& id, std::uint64_t n) {
              events[e] += n;
              last_event_source = id;
            },
            [this] { return now_ns; }) {}
  // The state after the sample, or -1 when refused.
  int admit(const std::string& id, std::int64_t stamp_ns, std::uint64_t sequence) {
    last = table.admit(id, stamp_ns, sequence);
    if (last.state == nullptr) return -1;
    return ++*last.state;
  }
  std::int64_t now_ns = 0;
  std::map<ServiceEvent, std::uint64_t> events;
  std::string last_event_source;
  SourceTable<int> table;
  SourceTable<int>::Admitted last;
};

TEST(Stamp, ArithmeticIsClampedAtTheExtremes) {
  EXPECT_EQ(stamp_diff_ns(kMax, kMin), kMax);
  EXPECT_EQ(stamp_diff_ns(kMin, kMax), -kMax) << "never INT64_MIN, so |d| is defined";
  EXPECT_EQ(stamp_distance_ns(kMin, kMax), kMax);
  EXPECT_EQ(stamp_add_ns(kMax, 1), kMax);
  EXPECT_EQ(stamp_add_ns(kMin, -1), -kMax);
  EXPECT_EQ(stamp_diff_ns(5, 3), 2);
  EXPECT_EQ(stamp_add_ns(-7, 3), -4);
}

TEST(SourceTable, AcceptsIncreasingStampsAndCountsGaps) {
  Harness h;
  EXPECT_EQ(h.admit("a", 100, 0), 1);
  EXPECT_EQ(h.admit("a", 200, 1), 2);
  EXPECT_EQ(h.admit("a", 300, 5), 3);
  EXPECT_EQ(h.last.missed_frames, 3u);
  EXPECT_EQ(h.admit("b", 50, 0), 1) << "another source has its own order";
  EXPECT_TRUE(h.events.empty());
}

TEST(SourceTable, ASmallStepBackIsRefusedAndChangesNothing) {
  Harness h;
  h.admit("a", 10 * kSecond, 0);
  EXPECT_EQ(h.admit("a", 10 * kSecond, 1), -1) << "a repeated stamp";
  EXPECT_EQ(h.last.refused, RejectReason::kStampNotIncreasing);
  EXPECT_EQ(h.admit("a", 9 * kSecond, 2), -1) << "1 s back: a reordering, not a restart";
  EXPECT_EQ(h.admit("a", 11 * kSecond, 3), 2) << "state kept";
  EXPECT_EQ(h.last.missed_frames, 0u) << "frames 1 and 2 were seen and refused, not missed";
  EXPECT_TRUE(h.events.empty());
}

TEST(SourceTable, ARestartedSourceIsResetNotRefused) {
  Harness h;
  for (std::uint64_t k = 0; k < 37; ++k) h.admit("replay", 1000 * kSecond + static_cast<std::int64_t>(k) * kSecond / 2, k);
  // The same recording again, recorded stamps and all: sequence and stamps start over.
  EXPECT_EQ(h.admit("replay", 1000 * kSecond, 0), 1) << "reset: its state starts afresh";
  EXPECT_EQ(h.events[ServiceEvent::kSourceResetSequence], 1u);
  for (std::uint64_t k = 1; k < 22; ++k) {
    EXPECT_EQ(h.admit("replay", 1000 * kSecond + static_cast<std::int64_t>(k) * kSecond / 2, k), static_cast<int>(k) + 1);
  }
  EXPECT_EQ(h.events.size(), 1u) << "logged and counted once";
}

TEST(SourceTable, AStampJumpBeyondTheBoundResetsTheSource) {
  config::SourceLimits limits;
  limits.set_max_stamp_jump_s(10);
  Harness h(limits);
  h.admit("a", 100 * kSecond, 0);
  h.admit("a", 101 * kSecond, 1);
  EXPECT_EQ(h.admit("a", 80 * kSecond, 2), 1) << "a clock reset 21 s back";
  EXPECT_EQ(h.events[ServiceEvent::kSourceResetStampJump], 1u);
  EXPECT_EQ(h.admit("a", 200 * kSecond, 3), 1) << "and 120 s forward";
  EXPECT_EQ(h.events[ServiceEvent::kSourceResetStampJump], 2u);
  EXPECT_EQ(h.admit("a", 209 * kSecond, 4), 2) << "9 s forward is within the bound";
}

TEST(SourceTable, AnyInt64StampIsHandled) {
  Harness h;
  EXPECT_EQ(h.admit("a", kMin, 0), 1);
  EXPECT_EQ(h.admit("a", kMin + 1, 1), 2);
  EXPECT_EQ(h.admit("a", kMax, 2), 1) << "from the lowest stamp to the highest: a jump, a reset";
  EXPECT_EQ(h.admit("a", kMax, 3), -1) << "nothing after INT64_MAX";
  EXPECT_EQ(h.admit("a", kMin, 4), 1) << "and back down: a jump again";
  EXPECT_EQ(h.admit("a", 0, 5), 1);
  EXPECT_EQ(h.events[ServiceEvent::kSourceResetStampJump], 3u);
}

TEST(SourceTable, ASequenceLeapIsANewNumberingNotAGap) {
  Harness h;
  h.admit("a", 1, 0);
  EXPECT_EQ(h.admit("a", 2, std::numeric_limits<std::uint64_t>::max()), 1);
  EXPECT_EQ(h.last.missed_frames, 0u) << "no absurd drop count";
  EXPECT_EQ(h.events[ServiceEvent::kSourceResetSequence], 1u);
}

TEST(SourceTable, IdleSourcesAreEvictedByTheReceiversClockNotTheirStamps) {
  config::SourceLimits limits;
  limits.set_idle_timeout_s(5);
  Harness h(limits);
  h.admit("quiet", 0, 0);
  h.now_ns = 3 * kSecond;
  h.admit("busy", 1, 0);
  h.now_ns = 6 * kSecond;
  h.table.evict_idle();
  EXPECT_EQ(h.table.size(), 1u);
  EXPECT_EQ(h.events[ServiceEvent::kSourceEvictedIdle], 1u);
  EXPECT_EQ(h.last_event_source, "quiet");
  // busy was accepted 4 s ago on the receiver's clock, whatever its stamps say: still in state.
  h.now_ns = 7 * kSecond;
  EXPECT_EQ(h.admit("busy", 2, 1), 2);
  EXPECT_EQ(h.admit("quiet", 0, 0), 1) << "an evicted source that comes back starts afresh";
}

TEST(SourceTable, AtTheCapTheLeastRecentlyUsedSourceMakesRoom) {
  config::SourceLimits limits;
  limits.set_max_sources(3);
  Harness h(limits);
  h.admit("a", 1, 0);
  h.admit("b", 1, 0);
  h.admit("c", 1, 0);
  h.admit("a", 2, 1);  // a is now the most recent; b the least
  EXPECT_EQ(h.admit("d", 1, 0), 1);
  EXPECT_EQ(h.table.size(), 3u);
  EXPECT_EQ(h.events[ServiceEvent::kSourceEvictedLru], 1u);
  EXPECT_EQ(h.last_event_source, "b");
  EXPECT_EQ(h.admit("a", 3, 2), 3) << "a kept its state";
  // A writer cycling through 100,000 source ids: the table never holds more than its cap.
  for (int i = 0; i < 100000; ++i) h.admit("hostile-" + std::to_string(i), 1, 0);
  EXPECT_EQ(h.table.size(), 3u);
}

// The state is the source's agents here: past the process's budget the least recently heard
// sources holding at least the mean share go whole, never the one whose frame is in hand.
TEST(SourceTable, PastTheAgentBudgetTheLeastRecentlyHeardOtherSourcesGo) {
  config::SourceLimits limits;
  limits.set_max_tracked_agents_total(100);
  Harness h(limits);
  const auto agents_of = [](const int& agents) { return static_cast<std::size_t>(agents); };
  auto frame = [&](const std::string& id, std::int64_t stamp, int agents) {
    h.last = h.table.admit(id, stamp, static_cast<std::uint64_t>(stamp));
    *h.last.state = agents;
    return h.table.enforce_agent_budget(id, agents_of);
  };
  EXPECT_EQ(frame("a", 1, 40), 40u);
  EXPECT_EQ(frame("b", 1, 40), 80u);
  EXPECT_EQ(frame("c", 1, 40), 80u) << "a, the least recently heard, went";
  EXPECT_EQ(h.events[ServiceEvent::kSourceEvictedBudget], 1u);
  EXPECT_EQ(h.last_event_source, "a");
  EXPECT_EQ(frame("b", 10, 40), 80u);
  EXPECT_EQ(h.table.size(), 2u);
  // One source over the budget alone: the others go, it stays (its own cap bounds it).
  EXPECT_EQ(frame("c", 10, 150), 150u);
  EXPECT_EQ(h.table.size(), 1u);
  EXPECT_EQ(h.events[ServiceEvent::kSourceEvictedBudget], 2u);
  EXPECT_EQ(h.last_event_source, "b");
  // A small source heard longest ago beside big ones: a big one goes, the small one keeps its state.
  Harness g(limits);
  for (const auto& [id, agents] : std::vector<std::pair<std::string, int>>{{"small", 5}, {"big1", 50}, {"big2", 50}}) {
    g.last = g.table.admit(id, 1, 0);
    *g.last.state = agents;
    g.table.enforce_agent_budget(id, agents_of);
  }
  EXPECT_EQ(g.last_event_source, "big1") << "not small, heard first but holding little";
  EXPECT_EQ(g.table.size(), 2u);
}

TEST(SourceTable, OversizedIdsAreRefusedAndContentRefusalsChangeNothing) {
  config::SourceLimits limits;
  limits.set_max_source_id_length(4);
  Harness h(limits);
  EXPECT_EQ(h.admit("toolong", 1, 0), -1);
  EXPECT_EQ(h.last.refused, RejectReason::kOversizedSourceId);
  EXPECT_EQ(h.table.size(), 0u);
  auto refused = h.table.admit("a", 1, 0, [] { return false; });
  EXPECT_EQ(refused.state, nullptr);
  EXPECT_EQ(h.table.size(), 0u) << "a first sample refused by content makes no source";
  h.admit("a", 1, 0);
  h.table.admit("a", 2, 1, [] { return false; });
  h.table.note_refused("a", 2);  // one that did not even convert
  EXPECT_EQ(h.admit("a", 4, 4), 2);
  EXPECT_EQ(h.last.missed_frames, 1u) << "3 never arrived; 1 and 2 were refused";
}

TEST(SourceTable, AFaultResetsItsSourceOnly) {
  Harness h;
  h.admit("a", 1, 0);
  h.admit("b", 1, 0);
  const auto error = h.table.run_guarded("a", [] { throw std::runtime_error("boom"); });
  ASSERT_TRUE(error);
  EXPECT_EQ(*error, "boom");
  EXPECT_EQ(h.events[ServiceEvent::kSourceResetInternalError], 1u);
  EXPECT_EQ(h.admit("a", 2, 1), 1) << "a starts afresh";
  EXPECT_EQ(h.admit("b", 2, 1), 2) << "b never noticed";
  EXPECT_FALSE(h.table.run_guarded("b", [] {}));
}

TEST(LatestPerSource, ABurstOfOneSourceDropsItsOwnOldestAndNeverAnothers) {
  LatestPerSource<int> pending(8, 3);
  EXPECT_EQ(pending.offer("calm", 1), 0u);
  for (int i = 0; i < 100; ++i) pending.offer("burst", 1000 + i);
  EXPECT_EQ(pending.offer("calm", 2), 0u);
  EXPECT_EQ(pending.offer("burst", 2000), 1u) << "beyond its depth: its own oldest goes";
  // Round robin, in the order the sources first had samples waiting: calm, burst, calm, burst...
  std::vector<int> order;
  while (auto s = pending.take(std::chrono::milliseconds(0))) order.push_back(*s);
  EXPECT_EQ(order, (std::vector<int>{1, 1098, 2, 1099, 2000}));
  EXPECT_FALSE(pending.take(std::chrono::milliseconds(1))) << "empty: waits, then nothing";
}

TEST(LatestPerSource, BoundedInSourcesAndFedAcrossThreads) {
  LatestPerSource<int> pending(2, 1);
  pending.offer("a", 1);
  pending.offer("b", 2);
  EXPECT_EQ(pending.offer("c", 3), 1u) << "a waited longest: its sample let go";
  EXPECT_EQ(pending.sources(), 2u);
  EXPECT_EQ(*pending.take(std::chrono::milliseconds(0)), 2);
  EXPECT_EQ(*pending.take(std::chrono::milliseconds(0)), 3);
  std::thread producer([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    pending.offer("late", 7);
  });
  const auto got = pending.take(std::chrono::seconds(10));
  producer.join();
  ASSERT_TRUE(got) << "a waiting take wakes when a sample arrives";
  EXPECT_EQ(*got, 7);
}

}  // namespace
}  // namespace roadcast::core

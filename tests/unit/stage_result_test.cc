// The stage contract: core::Expected (a value or why not), core::StageResult (what a stage
// refused, the frames it missed, its output), and core::SourceTable::run, the one admission of
// every stage that keeps per-source state.
#include <map>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "core/expected.h"
#include "core/source_table.h"
#include "core/stage_result.h"

namespace roadcast::core {
namespace {

TEST(Expected, HoldsAValueOrWhyNot) {
  const Expected<int> seven = 7;
  ASSERT_TRUE(seven);
  EXPECT_EQ(*seven, 7);
  Expected<std::string> refused = Unexpected{"k 64, limit 4"};
  ASSERT_FALSE(refused.has_value());
  EXPECT_EQ(refused.error(), "k 64, limit 4");
  try {
    refused.value();
    FAIL() << "value() of an error returned";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "k 64, limit 4") << "the error is what is thrown";
  }
}

TEST(StageResult, ARefusalOfTheWholeSampleDropsItsOutputAndNamesItsReason) {
  StageResult<int> r;
  r.output = 3;
  r.validation.rejections.push_back({RejectReason::kNonFiniteValue, AgentId{5}, "x is NaN"});
  EXPECT_FALSE(r.refused()) << "an agent dropped is no refusal of the sample";
  r.refuse(RejectReason::kTooManyEdges, "over the limit");
  EXPECT_FALSE(r.output);
  EXPECT_EQ(r.refused(), RejectReason::kTooManyEdges);
  EXPECT_EQ(r.validation.frame_refusal()->detail, "over the limit");
}

// A table whose state counts the samples since its source (re)started; the work can be made to
// refuse or to throw; the state's agents are its count.
struct RunHarness {
  explicit RunHarness(config::SourceLimits limits = {})
      : table(
            limits, [] { return 0; }, [this](ServiceEvent e, const std::string&, std::uint64_t n) { events[e] += n; },
            [] { return std::int64_t{0}; }) {}
  StageResult<int> run(const std::string& id, std::int64_t stamp_ns, std::uint64_t sequence, bool content_ok = true,
                       bool work_throws = false, bool work_refuses = false) {
    return table.run<int>(
        id, stamp_ns, sequence,
        [&](ValidationResult& v) {
          if (!content_ok) v.refuse(RejectReason::kTooManyAgents, "content");
          return content_ok;
        },
        [&](int& samples, StageResult<int>& r) {
          if (work_refuses) return r.refuse(RejectReason::kTooManyEdges, "work");
          ++samples;
          if (work_throws) throw std::runtime_error("injected");
          r.output = samples;
        },
        [](const int& samples) { return static_cast<std::size_t>(samples); });
  }
  std::map<ServiceEvent, std::uint64_t> events;
  SourceTable<int> table;
};

TEST(SourceTableRun, AdmitsChecksRunsAndCountsWhatWasMissed) {
  RunHarness h;
  EXPECT_EQ(h.run("a", 100, 0).output, 1);
  const auto gap = h.run("a", 200, 3);
  EXPECT_EQ(gap.output, 2);
  EXPECT_EQ(gap.missed_frames, 2u);
  const auto late = h.run("a", 150, 4);
  EXPECT_EQ(late.refused(), RejectReason::kStampNotIncreasing) << "the order is the table's to refuse";
  EXPECT_FALSE(late.output);
  const auto crowded = h.run("a", 300, 5, /*content_ok=*/false);
  EXPECT_EQ(crowded.refused(), RejectReason::kTooManyAgents);
  EXPECT_FALSE(crowded.output);
  const auto next = h.run("a", 400, 6);
  EXPECT_EQ(next.output, 3) << "the refused samples left the state as it was";
  EXPECT_EQ(next.missed_frames, 0u) << "and are not counted again as missed";
}

TEST(SourceTableRun, AWorkThatRefusesKeepsTheStateAndOneThatThrowsResetsIt) {
  RunHarness h;
  h.run("a", 100, 0);
  const auto refused = h.run("a", 200, 1, true, false, /*work_refuses=*/true);
  EXPECT_EQ(refused.refused(), RejectReason::kTooManyEdges);
  EXPECT_EQ(h.run("a", 300, 2).output, 2) << "the state unchanged, no reset";
  EXPECT_EQ(h.events[ServiceEvent::kSourceResetInternalError], 0u);
  const auto thrown = h.run("a", 400, 3, true, /*work_throws=*/true);
  EXPECT_EQ(thrown.refused(), RejectReason::kInternalError);
  EXPECT_EQ(thrown.validation.frame_refusal()->detail, "injected");
  EXPECT_FALSE(thrown.output);
  EXPECT_EQ(h.events[ServiceEvent::kSourceResetInternalError], 1u);
  EXPECT_EQ(h.run("a", 500, 4).output, 1) << "the source starts afresh";
}

TEST(SourceTableRun, AnOutputKeepsTheAgentBudgetByLettingOthersGo) {
  config::SourceLimits limits;
  limits.set_max_tracked_agents_total(3);
  RunHarness h(limits);
  h.run("a", 100, 0);
  h.run("a", 200, 1);  // a holds 2
  h.run("b", 100, 0);
  EXPECT_EQ(h.table.size(), 2u) << "3 agents: within the budget";
  h.run("b", 200, 1);  // 4: a goes, b is kept though it alone is over
  EXPECT_EQ(h.table.size(), 1u);
  EXPECT_EQ(h.events[ServiceEvent::kSourceEvictedBudget], 1u);
  EXPECT_EQ(h.run("b", 300, 2).output, 3);
}

}  // namespace
}  // namespace roadcast::core

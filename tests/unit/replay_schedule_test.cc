// roadcast-replay's schedule of several scenes at once: every scene from t = 0 (or a recording's
// sources at their offsets), earliest frame first, and looping with stamps that keep rising.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "data/replay_schedule.h"

namespace roadcast::data {
namespace {

constexpr std::int64_t kStep = 100'000'000;

core::Scene scene_of(std::int64_t first_stamp_ns, int frames) {
  core::Scene s;
  s.step_ns = kStep;
  for (int i = 0; i < frames; ++i) {
    core::Frame f;
    f.stamp_ns = first_stamp_ns + i * kStep;
    s.frames.push_back(f);
  }
  return s;
}

// "source@time_ms+offset_ms" of each frame due, until the schedule ends or `limit` frames.
std::string played(ReplaySchedule& schedule, int limit = 100) {
  std::string out;
  for (int n = 0; n < limit; ++n) {
    const auto due = schedule.next();
    if (!due) break;
    out += std::to_string(due->source) + "@" + std::to_string(due->at_ns / 1'000'000) + "+" +
           std::to_string(due->loop_offset_ns / 1'000'000) + " ";
  }
  return out;
}

TEST(ReplaySchedule, ScenesOfADatasetStartTogetherAndInterleaveByTime) {
  // Stamps of different epochs: each scene starts at its own first frame.
  const core::Scene a = scene_of(5'000'000'000, 3), b = scene_of(900'000'000'000, 2);
  ReplaySchedule schedule({{&a, a.frames.front().stamp_ns}, {&b, b.frames.front().stamp_ns}}, false);
  EXPECT_EQ(played(schedule), "0@0+0 1@0+0 0@100+0 1@100+0 0@200+0 ");
  EXPECT_FALSE(schedule.next()) << "ended, not looping";
}

TEST(ReplaySchedule, ARecordingsSourcesKeepTheirOffsets) {
  const core::Scene a = scene_of(1'000'000'000, 2), b = scene_of(1'150'000'000, 2);
  ReplaySchedule schedule({{&a, 1'000'000'000}, {&b, 1'000'000'000}}, false);
  EXPECT_EQ(played(schedule), "0@0+0 0@100+0 1@150+0 1@250+0 ");
}

TEST(ReplaySchedule, LoopingEverySceneStartsAgainAfterTheLongestWithItsStampsMovedOnByItsOwnSpan) {
  const core::Scene a = scene_of(0, 3), b = scene_of(0, 1);
  ReplaySchedule schedule({{&a, 0}, {&b, 0}}, true);
  // a spans 300 ms (three frames of 100 ms), b 100 ms: the second loop starts at 300 ms.
  EXPECT_EQ(played(schedule, 8), "0@0+0 1@0+0 0@100+0 0@200+0 0@300+300 1@300+100 0@400+300 0@500+300 ");
}

TEST(ReplaySchedule, ASceneWithoutFramesIsRefused) {
  const core::Scene empty;
  EXPECT_THROW(ReplaySchedule({{&empty, 0}}, false), std::invalid_argument);
}

}  // namespace
}  // namespace roadcast::data

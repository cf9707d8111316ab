#include <set>

#include <gtest/gtest.h>

#include "data/scene_split.h"
#include "data/trajectory_window.h"

namespace roadcast::data {
namespace {

core::Scene track_with_gap() {
  core::Scene s;
  s.name = "gappy";
  s.step_ns = 100;
  for (int i = 0; i < 12; ++i) {
    if (i == 6) continue;  // a gap
    core::Frame f;
    f.index = i;
    f.stamp_ns = i * 100;
    core::Agent a;
    a.id = 1;
    a.x_m = i;
    a.y_m = -i;
    f.agents.push_back(a);
    s.frames.push_back(f);
  }
  return s;
}

TEST(Windows, NeverStraddleAGapAndKeepGroundTruthAsRecorded) {
  WindowOptions o;
  o.observed = 2;
  o.predicted = 2;
  const auto w = make_windows(track_with_gap(), o);
  // Runs 0..5 (6 frames -> 3 windows) and 7..11 (5 frames -> 2 windows).
  ASSERT_EQ(w.size(), 5u);
  std::set<std::int64_t> starts;
  for (const auto& x : w) starts.insert(x.first_index);
  EXPECT_EQ(starts, (std::set<std::int64_t>{0, 1, 2, 7, 8}));
  const auto& last = w.back();
  EXPECT_EQ(last.first_index, 8);
  EXPECT_DOUBLE_EQ(last.observed_m(0, 0), 8.0);
  EXPECT_DOUBLE_EQ(last.future_m(0, 1), 11.0);
  EXPECT_DOUBLE_EQ(last.future_m(1, 1), -11.0);
  o.stride = 2;
  EXPECT_EQ(make_windows(track_with_gap(), o).size(), 3u);
  o.observed = 0;
  EXPECT_THROW(make_windows(track_with_gap(), o), std::invalid_argument);
}

TEST(SceneSplit, ByFileNameStableAndNearTheFraction) {
  auto test_side = [](const std::string& folder, double fraction, std::uint64_t seed) {
    std::set<std::string> test;
    for (int i = 0; i < 1000; ++i) {
      const std::string file = std::to_string(i) + ".csv";
      if (is_test_scene(folder + file, fraction, seed)) test.insert(file);
    }
    return test;
  };
  const auto a = test_side("/data/argoverse/", 0.2, 7);
  EXPECT_NEAR(static_cast<double>(a.size()), 200.0, 40.0);
  EXPECT_EQ(a, test_side("/elsewhere/", 0.2, 7)) << "the side depends on the file name only, not the folder";
  EXPECT_NE(a, test_side("/data/argoverse/", 0.2, 8)) << "another seed, another split";
  EXPECT_TRUE(test_side("/d/", 0.0, 7).empty());
}

}  // namespace
}  // namespace roadcast::data

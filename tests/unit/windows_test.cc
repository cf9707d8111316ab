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

TEST(SceneSplit, ByWholeSceneStableAndNearTheFraction) {
  std::vector<core::Scene> scenes;
  for (int i = 0; i < 1000; ++i) {
    core::Scene s;
    s.name = "/data/argoverse/" + std::to_string(i) + ".csv";
    scenes.push_back(s);
  }
  const SceneSplit a = split_scenes(scenes, 0.2, 7);
  EXPECT_EQ(a.train.size() + a.test.size(), 1000u);
  EXPECT_NEAR(static_cast<double>(a.test.size()), 200.0, 40.0);
  // The side depends on the file name only, not on the folder or the order.
  std::vector<core::Scene> moved(scenes.rbegin(), scenes.rend());
  for (auto& s : moved) s.name = "/elsewhere/" + s.name.substr(s.name.rfind('/') + 1);
  const SceneSplit b = split_scenes(moved, 0.2, 7);
  std::set<std::string> ta, tb;
  for (const auto& s : a.test) ta.insert(s.name.substr(s.name.rfind('/') + 1));
  for (const auto& s : b.test) tb.insert(s.name.substr(s.name.rfind('/') + 1));
  EXPECT_EQ(ta, tb);
  const SceneSplit c = split_scenes(scenes, 0.2, 8);
  std::set<std::string> tc;
  for (const auto& s : c.test) tc.insert(s.name.substr(s.name.rfind('/') + 1));
  EXPECT_NE(ta, tc) << "another seed, another split";
}

}  // namespace
}  // namespace roadcast::data

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "data/dataset_format.h"
#include "data/row_format.h"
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

// Neighbours are the agents near the agent in its last observed frame, nearest first, each over
// the observed frames, NaN where a frame lacks it; the future never enters.
TEST(Windows, RecordTheNeighboursOfTheLastObservedFrameNearestFirst) {
  core::Scene s;
  s.step_ns = 100;
  for (int i = 0; i < 5; ++i) {
    core::Frame f;
    f.index = i;
    f.stamp_ns = i * 100;
    auto add = [&](core::AgentId id, double x, double y) {
      core::Agent a;
      a.id = id;
      a.x_m = x;
      a.y_m = y;
      f.agents.push_back(a);
    };
    add(1, i, 0);
    if (i != 1) add(2, i, 6);  // 6 m away, missing from frame 1
    add(3, i + 3, 0);          // 3 m ahead
    if (i < 2) add(4, i, 2);   // gone by the last observed frame
    add(5, i, 20);             // too far
    s.frames.push_back(f);
  }
  WindowOptions o{3, 2, 10, 10.0};
  const auto all = make_windows(s, o);
  const auto w = std::find_if(all.begin(), all.end(), [](const TrajectoryWindow& x) { return x.agent == 1; });
  ASSERT_NE(w, all.end());
  ASSERT_EQ(w->neighbours_m.rows(), 4) << "agents 3 and 2; 4 left before frame 2, 5 is 20 m off";
  ASSERT_EQ(w->neighbours_m.cols(), 3);
  EXPECT_DOUBLE_EQ(w->neighbours_m(0, 2), 5.0) << "agent 3 first, in frame 2";
  EXPECT_DOUBLE_EQ(w->neighbours_m(0, 0), 3.0);
  EXPECT_DOUBLE_EQ(w->neighbours_m(3, 0), 6.0) << "agent 2 second";
  EXPECT_TRUE(std::isnan(w->neighbours_m(2, 1)) && std::isnan(w->neighbours_m(3, 1))) << "agent 2 is not in frame 1";
  o.max_neighbours = 1;
  const auto nearest = make_windows(s, o);
  ASSERT_EQ(nearest.front().neighbours_m.rows(), 2) << "the nearest one only";
  EXPECT_DOUBLE_EQ(nearest.front().neighbours_m(0, 2), 5.0) << "agent 3";
  o.neighbour_radius_m = 0.0;
  EXPECT_EQ(make_windows(s, o).front().neighbours_m.rows(), 0) << "none without a radius";
  o.neighbour_radius_m = -1.0;
  EXPECT_THROW(make_windows(s, o), std::invalid_argument);
}

TEST(SceneSplit, ByRecordingStableAndNearTheFraction) {
  const auto argoverse = make_row_format(DatasetFormat::kArgoverse1);
  auto test_side = [&](const std::string& folder, double fraction, std::uint64_t seed) {
    std::set<std::string> test;
    for (int i = 0; i < 1000; ++i) {
      const std::string file = std::to_string(i) + ".csv";
      if (is_test_recording(argoverse->origin_of(folder + file).recording, fraction, seed)) test.insert(file);
    }
    return test;
  };
  const auto a = test_side("/data/argoverse/", 0.2, 7);
  EXPECT_NEAR(static_cast<double>(a.size()), 200.0, 40.0);
  EXPECT_EQ(a, test_side("/elsewhere/", 0.2, 7)) << "the side depends on the file name only, not the folder";
  EXPECT_NE(a, test_side("/data/argoverse/", 0.2, 8)) << "another seed, another split";
  EXPECT_TRUE(test_side("/d/", 0.0, 7).empty());
  EXPECT_EQ(argoverse->origin_of("/data/argoverse/12.csv").place, "") << "Argoverse names no place";
}

// Every INTERACTION location numbers its recordings from 000, and a recording's vehicles and
// pedestrians are two files: the key is the location and the number.
TEST(SceneSplit, InteractionsRecordingIsItsLocationAndNumber) {
  const auto interaction = make_row_format(DatasetFormat::kInteraction);
  const auto vehicles = interaction->origin_of("/d/recorded_trackfiles/DR_USA_Roundabout_FT/vehicle_tracks_007.csv");
  EXPECT_EQ(vehicles.recording, "DR_USA_Roundabout_FT/007");
  EXPECT_EQ(vehicles.place, "DR_USA_Roundabout_FT");
  EXPECT_EQ(interaction->origin_of("/elsewhere/DR_USA_Roundabout_FT/pedestrian_tracks_007.csv").recording, vehicles.recording)
      << "one recording's two files: one side";
  EXPECT_NE(interaction->origin_of("/d/DR_CHN_Roundabout_LN/vehicle_tracks_007.csv").recording, vehicles.recording);
  EXPECT_EQ(interaction->origin_of("/d/DR_X/tracks.csv").recording, "tracks.csv") << "not numbered: its file name";
  // Across the locations' vehicle_tracks_000 .. 009, both sides are taken.
  std::set<bool> sides;
  for (const char* place : {"DR_USA_Roundabout_FT", "DR_USA_Intersection_GL", "DR_CHN_Roundabout_LN", "DR_DEU_Merging_MT"}) {
    for (int i = 0; i < 10; ++i) {
      const auto o = interaction->origin_of(std::string("/d/") + place + "/vehicle_tracks_00" + std::to_string(i) + ".csv");
      sides.insert(is_test_recording(o.recording, 0.2, 7));
    }
  }
  EXPECT_EQ(sides.size(), 2u);
}

TEST(SceneSplit, ByPlaceEveryPlaceOfTwoOrMoreRecordingsIsTestedAtItsShare) {
  // Places of 1, 2, 4, 18 and 50 recordings, each recording as two files (vehicles, pedestrians).
  std::vector<std::pair<std::string, std::string>> pairs;
  const std::map<std::string, int> sizes = {{"ONE", 1}, {"TWO", 2}, {"LN", 4}, {"MA", 18}, {"FT", 50}};
  for (const auto& [place, n] : sizes) {
    for (int r = 0; r < n; ++r) {
      for (int file = 0; file < 2; ++file) pairs.emplace_back(place, place + "/" + std::to_string(r));
    }
  }
  const std::set<std::string> test = test_recordings_by_place(pairs, 0.2, 1);
  const auto tested_at = [&](const std::string& place) {
    return std::count_if(test.begin(), test.end(), [&](const std::string& r) { return r.rfind(place + "/", 0) == 0; });
  };
  EXPECT_EQ(tested_at("ONE"), 0) << "a single recording trains";
  EXPECT_EQ(tested_at("TWO"), 1) << "at least one, never all";
  EXPECT_EQ(tested_at("LN"), 1);
  EXPECT_EQ(tested_at("MA"), 4) << "round(0.2 x 18)";
  EXPECT_EQ(tested_at("FT"), 10);
  EXPECT_EQ(test, test_recordings_by_place(std::vector(pairs.rbegin(), pairs.rend()), 0.2, 1)) << "the order read does not matter";
  EXPECT_NE(test, test_recordings_by_place(pairs, 0.2, 2)) << "another seed, another split";
  // Within a place, the recordings of lowest hash: those the hash rule takes at a fraction that
  // takes that many are among them.
  std::set<std::string> by_hash;
  for (int r = 0; r < 50; ++r) {
    if (is_test_recording("FT/" + std::to_string(r), 0.05, 1)) by_hash.insert("FT/" + std::to_string(r));
  }
  ASSERT_LE(by_hash.size(), 10u);
  for (const std::string& r : by_hash) EXPECT_EQ(test.count(r), 1u) << r;
}

}  // namespace
}  // namespace roadcast::data

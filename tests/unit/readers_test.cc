#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "data/dataset_reader.h"
#include "data/trajectory_window.h"

namespace roadcast::data {
namespace {

namespace fs = std::filesystem;

std::string write_fixture(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(testing::TempDir()) / "roadcast_readers";
  fs::create_directories(dir);
  const std::string path = (dir / name).string();
  std::ofstream(path) << text;
  return path;
}

const core::Agent* find_agent(const core::Frame& f, const core::Scene& s, const std::string& source_id) {
  for (const auto& a : f.agents) {
    if (s.source_ids.at(a.id) == source_id) return &a;
  }
  return nullptr;
}

TEST(Readers, ApolloScape) {
  const std::string path = write_fixture("apollo.txt",
                                         "0 1 2 119.459 64.591 39.448 11.101 3.134 3.276 -3.116\n"
                                         "0 2 3 111.692 82.858 38.785 0.348 0.594 1.168 0.03\n"
                                         "1 1 2 119.9 64.6 39.4 11.101 3.134 3.276 -3.1\n"
                                         "3 2 4 112.0 83.0 38.785 0.348 0.594 1.168 0.03\n");
  EXPECT_EQ(detect_format(path), DatasetFormat::kApolloScape);
  core::ReadReport r;
  const core::Scene s = read_scene_file(path, std::nullopt, r);
  EXPECT_EQ(r.error_count, 0);
  EXPECT_EQ(s.step_ns, 500'000'000);
  ASSERT_EQ(s.frames.size(), 3u);
  EXPECT_EQ(s.frames[2].index, 3) << "frame 2 is missing: a gap, not filled";
  EXPECT_EQ(s.frame_at(2), nullptr);
  const core::Agent* truck = find_agent(s.frames[0], s, "1");
  ASSERT_NE(truck, nullptr);
  EXPECT_EQ(truck->cls, core::AgentClass::kTruck);
  EXPECT_DOUBLE_EQ(truck->x_m, 119.459);
  EXPECT_DOUBLE_EQ(truck->length_m, 11.101);
  EXPECT_EQ(find_agent(s.frames[0], s, "2")->cls, core::AgentClass::kPedestrian);
  EXPECT_EQ(find_agent(s.frames[2], s, "2")->cls, core::AgentClass::kCyclist);
}

TEST(Readers, Argoverse1) {
  const std::string path = write_fixture("7.csv",
                                         "TIMESTAMP,TRACK_ID,OBJECT_TYPE,X,Y,CITY_NAME\n"
                                         "315971499.0250085,00000000-0000-0000-0000-000000000000,AV,2661.0,1145.7,PIT\n"
                                         "315971499.0250085,00000000-0000-0000-0000-000000070303,OTHERS,2647.0,1133.7,PIT\n"
                                         "315971499.1250085,00000000-0000-0000-0000-000000000000,AV,2662.0,1146.7,PIT\n"
                                         "315971499.1250085,00000000-0000-0000-0000-000000070324,AGENT,2687.0,1170.6,PIT\n");
  EXPECT_EQ(detect_format(path), DatasetFormat::kArgoverse1);
  core::ReadReport r;
  const core::Scene s = read_scene_file(path, std::nullopt, r);
  EXPECT_EQ(r.error_count, 0);
  ASSERT_EQ(s.frames.size(), 2u);
  EXPECT_EQ(s.frames[1].index, 1);
  EXPECT_EQ(s.frames[1].stamp_ns - s.frames[0].stamp_ns, 100'000'000);
  EXPECT_EQ(find_agent(s.frames[0], s, "00000000-0000-0000-0000-000000070303")->cls, core::AgentClass::kOther);
  EXPECT_EQ(find_agent(s.frames[1], s, "00000000-0000-0000-0000-000000070324")->cls, core::AgentClass::kCar);
  EXPECT_EQ(s.source_ids.size(), 3u);
}

TEST(Readers, Argoverse2) {
  const std::string path =
      write_fixture("scenario.csv",
                    "timestep,track_id,object_type,object_category,observed,position_x,position_y,heading,velocity_x,velocity_y\n"
                    "0,138902,vehicle,0,1,-436.0899,1311.1899,1.9238,-0.7236,2.3575\n"
                    "0,AV,bus,3,1,-425.2,1413.6,1.49,0.93,10.27\n"
                    "1,138902,vehicle,0,1,-436.1,1311.4,1.9238,-0.7236,2.3575\n");
  EXPECT_EQ(detect_format(path), DatasetFormat::kArgoverse2);
  core::ReadReport r;
  const core::Scene s = read_scene_file(path, std::nullopt, r);
  EXPECT_EQ(r.error_count, 0);
  ASSERT_EQ(s.frames.size(), 2u);
  const core::Agent* v = find_agent(s.frames[0], s, "138902");
  ASSERT_TRUE(v && v->has_velocity);
  EXPECT_DOUBLE_EQ(v->vy_mps, 2.3575);
  EXPECT_EQ(find_agent(s.frames[0], s, "AV")->cls, core::AgentClass::kTruck);
}

TEST(Readers, Lyft) {
  const std::string path = write_fixture("lyft.csv",
                                         "frame_index,timestamp_ns,track_id,x,y,yaw,length,width,height,vx,vy,label,label_prob\n"
                                         "0,1571846881502692276,1,-655.0327,1059.1473,2.26882,4.753,1.904,1.741,0.000,0.000,CAR,1.000\n"
                                         "0,1571846881502692276,2,-678.9785,1084.4475,2.19073,0.5,0.5,1.7,0.3,0.1,PEDESTRIAN,0.9\n"
                                         "1,1571846881602655686,1,-655.1,1059.2,2.26882,4.753,1.904,1.741,-0.5,0.6,CAR,1.000\n");
  EXPECT_EQ(detect_format(path), DatasetFormat::kLyft);
  core::ReadReport r;
  const core::Scene s = read_scene_file(path, std::nullopt, r);
  EXPECT_EQ(r.error_count, 0);
  ASSERT_EQ(s.frames.size(), 2u);
  EXPECT_EQ(s.frames[0].stamp_ns, 1571846881502692276);
  EXPECT_EQ(s.frames[1].index, 1) << "99.96 ms lands on the next 100 ms slot";
  EXPECT_EQ(s.off_grid_frames, 0);
  EXPECT_FALSE(s.irregular());
  EXPECT_EQ(find_agent(s.frames[0], s, "2")->cls, core::AgentClass::kPedestrian);
  EXPECT_DOUBLE_EQ(find_agent(s.frames[1], s, "1")->vx_mps, -0.5);
}

TEST(Readers, Interaction) {
  const std::string path = write_fixture("vehicle_tracks_000.csv",
                                         "track_id,frame_id,timestamp_ms,agent_type,x,y,vx,vy,psi_rad,length,width\n"
                                         "1,1,100,car,1000.5,980.2,5.1,0.2,0.04,4.6,1.8\n"
                                         "P1,1,100,pedestrian/bicycle,1005.0,975.0,1.0,0.5,,,\n"
                                         "1,2,200,car,1001.0,980.22,5.1,0.2,0.04,4.6,1.8\n");
  EXPECT_EQ(detect_format(path), DatasetFormat::kInteraction);
  core::ReadReport r;
  const core::Scene s = read_scene_file(path, std::nullopt, r);
  EXPECT_EQ(r.error_count, 0) << (r.errors.empty() ? "" : r.errors[0]);
  ASSERT_EQ(s.frames.size(), 2u);
  const core::Agent* p = find_agent(s.frames[0], s, "P1");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->cls, core::AgentClass::kPedestrian);
  EXPECT_EQ(p->length_m, 0.0) << "empty size fields read as 0";
  EXPECT_FALSE(p->has_heading) << "an empty psi_rad records no heading";
  const core::Agent* car = find_agent(s.frames[1], s, "1");
  ASSERT_NE(car, nullptr);
  EXPECT_TRUE(car->has_heading);
  EXPECT_DOUBLE_EQ(car->heading_rad, 0.04);
  EXPECT_EQ(s.frames[1].stamp_ns, 200'000'000);
  // A window's truth ends with the heading and speed recorded there, for the challenge's miss.
  const auto windows = make_windows(s, {.observed = 1, .predicted = 1});
  ASSERT_EQ(windows.size(), 1u);
  EXPECT_DOUBLE_EQ(windows[0].final_heading_rad, 0.04);
  EXPECT_DOUBLE_EQ(windows[0].final_speed_mps, std::hypot(5.1, 0.2));
}

TEST(Readers, NgsimTxtInFeet) {
  const std::string path =
      write_fixture("trajectories-0750am-0805am.txt",
                    "   1   12   884 1113433136100  16.884 48.213 6042842.116 2133117.662 14.3 6.4 2 12.50 0.00 2 0 0 0.00 0.00\n"
                    "   1   13   884 1113433136200  16.938 49.463 6042842.012 2133118.909 14.3 6.4 2 12.50 0.00 2 0 0 0.00 0.00\n"
                    "   2   13   884 1113433136200  30.0 60.0 6042842.012 2133118.909 40.0 8.5 3 12.50 0.00 3 0 0 0.00 0.00\n");
  EXPECT_EQ(detect_format(path), DatasetFormat::kNgsimTxt);
  core::ReadReport r;
  const core::Scene s = read_scene_file(path, std::nullopt, r);
  EXPECT_EQ(r.error_count, 0);
  ASSERT_EQ(s.frames.size(), 2u);
  const core::Agent* a = find_agent(s.frames[0], s, "1");
  EXPECT_NEAR(a->x_m, 16.884 * 0.3048, 1e-12);
  EXPECT_NEAR(a->y_m, 48.213 * 0.3048, 1e-12);
  EXPECT_NEAR(a->length_m, 14.3 * 0.3048, 1e-12);
  EXPECT_EQ(find_agent(s.frames[1], s, "2")->cls, core::AgentClass::kTruck);
}

TEST(Readers, NgsimCsvExport) {
  const std::string path =
      write_fixture("ngsim.csv",
                    "Vehicle_ID,Frame_ID,Total_Frames,Global_Time,Local_X,Local_Y,Global_X,Global_Y,v_length,v_Width,v_Class,v_Vel\n"
                    "5,100,300,1118846980200,10.0,100.0,0,0,15.0,6.0,1,20.0\n");
  EXPECT_EQ(detect_format(path), DatasetFormat::kNgsimCsv);
  core::ReadReport r;
  const core::Scene s = read_scene_file(path, std::nullopt, r);
  ASSERT_EQ(s.frames.size(), 1u);
  EXPECT_EQ(s.frames[0].agents[0].cls, core::AgentClass::kCyclist);
  EXPECT_NEAR(s.frames[0].agents[0].y_m, 30.48, 1e-12);
}

TEST(Readers, EthUcy) {
  const std::string path = write_fixture("biwi_eth.txt",
                                         "780.0\t1.0\t8.46\t3.59\n780.0\t2.0\t9.57\t3.79\n790.0\t1.0\t8.80\t3.70\n"
                                         "800.0\t1.0\t9.1\t3.8\n");
  EXPECT_EQ(detect_format(path), DatasetFormat::kEthUcy);
  core::ReadReport r;
  const core::Scene s = read_scene_file(path, std::nullopt, r);
  EXPECT_EQ(r.error_count, 0);
  EXPECT_EQ(s.step_ns, 400'000'000) << "10 video frames at 25 fps";
  ASSERT_EQ(s.frames.size(), 3u);
  EXPECT_EQ(s.frames[0].agents.size(), 2u);
  EXPECT_EQ(s.frames[0].agents[0].cls, core::AgentClass::kPedestrian);
}

TEST(Readers, MalformedLinesAreSkippedWithFileLineAndReason) {
  const std::string path = write_fixture("bad.txt",
                                         "0 1 1 10.0 10.0 0 4 2 1.5 0\n"
                                         "0 2 1 abc 10.0 0 4 2 1.5 0\n"
                                         "0 3 9 12.0 10.0 0 4 2 1.5 0\n"
                                         "0 4 1 13.0\n"
                                         "\n"
                                         "0 1 1 14.0 10.0 0 4 2 1.5 0\n"
                                         "1 5 1 nan 10.0 0 4 2 1.5 0\n"
                                         "1 6 1 15.0 10.0 0 4 2 1.5 0\n");
  core::ReadReport r;
  const core::Scene s = read_scene_file(path, DatasetFormat::kApolloScape, r);
  ASSERT_EQ(r.errors.size(), 6u);
  EXPECT_EQ(r.error_count, 6);
  EXPECT_NE(r.errors[0].find(path + ":2: column 4: 'abc' is not a number"), std::string::npos) << r.errors[0];
  EXPECT_NE(r.errors[1].find(path + ":3: unknown agent class '9'"), std::string::npos) << r.errors[1];
  EXPECT_NE(r.errors[2].find(path + ":4: 4 fields"), std::string::npos) << r.errors[2];
  // from_chars reads "nan": the validator refuses the non-finite coordinate, naming the line.
  EXPECT_EQ(r.rejected.count(core::RejectReason::kUnknownClass), 1);
  EXPECT_EQ(r.rejected.count(core::RejectReason::kDuplicateId), 2);
  EXPECT_EQ(r.rejected.count(core::RejectReason::kNonFiniteValue), 1);
  bool duplicate_named = false, nan_named = false;
  for (const auto& e : r.errors) {
    duplicate_named |= e.find(path + ":1: agent '1'") != std::string::npos || e.find(path + ":6: agent '1'") != std::string::npos;
    nan_named |= e.find(path + ":7: agent '5'") != std::string::npos;
  }
  EXPECT_TRUE(duplicate_named);
  EXPECT_TRUE(nan_named);
  // What was valid is kept: agent 6 in frame 1. Frame 0 keeps nothing (1 duplicated, others bad),
  // so it is no frame of the scene (the replay would send an empty frame).
  ASSERT_EQ(s.frames.size(), 1u);
  EXPECT_EQ(s.frames[0].index, 1);
  ASSERT_EQ(s.frames[0].agents.size(), 1u);
  EXPECT_DOUBLE_EQ(s.frames[0].agents[0].x_m, 15.0);
}

TEST(Readers, StampsBeyondWhatARecordingCanSpanAreMalformedLines) {
  // Found by fuzz_dataset_reader: a frame number of 2^62 made the stamps' differences overflow.
  const std::string path = write_fixture("far.txt",
                                         "0 1 1 10.0 10.0 0 4 2 1.5 0\n"
                                         "9223372036854775807 2 1 11.0 10.0 0 4 2 1.5 0\n"
                                         "-9223372036854775807 3 1 12.0 10.0 0 4 2 1.5 0\n"
                                         "1 1 1 10.5 10.0 0 4 2 1.5 0\n");
  core::ReadReport r;
  const core::Scene s = read_scene_file(path, DatasetFormat::kApolloScape, r);
  ASSERT_EQ(r.errors.size(), 2u);
  EXPECT_NE(r.errors[0].find(path + ":2: column 1: 9223372036854775807 is beyond the time a recording can span"), std::string::npos)
      << r.errors[0];
  EXPECT_EQ(s.frames.size(), 2u);
  const std::string eth = write_fixture("far_eth.txt", "0 1 1.0 1.0\n1e300 1 2.0 2.0\n-1e17 2 1.0 1.0\n10 1 1.5 1.0\n");
  core::ReadReport re;
  const core::Scene se = read_scene_file(eth, DatasetFormat::kEthUcy, re);
  EXPECT_EQ(re.errors.size(), 2u) << "1e300 and -1e17 frames (x 40 ms) are beyond 146 years";
  EXPECT_EQ(se.frames.size(), 2u);
}

TEST(Readers, IrregularStampsAreFlaggedAndCollidingFramesReported) {
  // 10 Hz nominal, recorded at about 7 Hz, with one frame 40 ms after the one before.
  const std::string path = write_fixture("irregular.csv",
                                         "TIMESTAMP,TRACK_ID,OBJECT_TYPE,X,Y,CITY_NAME\n"
                                         "0.00,a,AV,0,0,PIT\n0.14,a,AV,1,0,PIT\n0.28,a,AV,2,0,PIT\n"
                                         "0.32,a,AV,2.3,0,PIT\n0.42,a,AV,3,0,PIT\n");
  core::ReadReport r;
  const core::Scene s = read_scene_file(path, std::nullopt, r);
  EXPECT_TRUE(s.irregular());
  EXPECT_EQ(s.skipped_frames, 1);
  EXPECT_EQ(s.frames.size(), 4u);
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_NE(r.errors[0].find(path + ":5: frame at stamp"), std::string::npos) << r.errors[0];
}

TEST(Readers, MissingHeaderColumnIsAnErrorNamingIt) {
  const std::string path = write_fixture("nocol.csv", "TIMESTAMP,TRACK_ID,OBJECT_TYPE,X,CITY_NAME\n1,a,AV,1,PIT\n");
  core::ReadReport r;
  try {
    read_scene_file(path, std::nullopt, r);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":1: header has no column 'Y'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_scene_file(write_fixture("what.txt", "hello world\n"), std::nullopt, r), std::runtime_error);
}

TEST(Readers, FolderReadsRecognisedFilesAndListsTheRest) {
  const fs::path dir = fs::path(testing::TempDir()) / "roadcast_folder";
  fs::create_directories(dir);
  std::ofstream((dir / "10.txt").string()) << "0 1 1 10 10 0 4 2 1.5 0\n";
  std::ofstream((dir / "9.txt").string()) << "0 1 1 10 10 0 4 2 1.5 0\n";
  std::ofstream((dir / "README.md").string()) << "# notes\n";
  std::ofstream((dir / "ego.csv").string()) << "frame_index,timestamp_ns,x,y,z,yaw\n0,1,2,3,4,5\n";
  core::ReadReport r;
  const auto scenes = read_dataset(dir.string(), std::nullopt, r);
  ASSERT_EQ(scenes.size(), 2u);
  EXPECT_EQ(fs::path(scenes[0].name).filename(), "9.txt") << "numeric names in numeric order";
  EXPECT_EQ(r.skipped_files.size(), 2u);
  EXPECT_THROW(read_dataset((dir / "absent").string(), std::nullopt, r), std::runtime_error);
}

TEST(DatasetFormat, NamesRoundTrip) {
  for (const auto& name : dataset_format_names()) {
    const auto f = dataset_format_from_name(name);
    ASSERT_TRUE(f);
    EXPECT_EQ(dataset_format_name(*f), name);
  }
  EXPECT_FALSE(dataset_format_from_name("kitti"));
}

// The real recordings in ../shared/data, when this machine has them.
class SharedData : public testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(ROADCAST_SHARED_DATA)) GTEST_SKIP() << "no " << ROADCAST_SHARED_DATA << " on this machine";
  }
  static std::string at(const std::string& rel) { return std::string(ROADCAST_SHARED_DATA) + "/" + rel; }
};

TEST_F(SharedData, ApolloScapeFolder) {
  core::ReadReport r;
  const auto scenes = read_dataset(at("apolloscape/prediction_train"), std::nullopt, r);
  EXPECT_EQ(scenes.size(), 43u);
  EXPECT_EQ(r.error_count, 0) << (r.errors.empty() ? "" : r.errors[0]);
  for (const auto& s : scenes) {
    EXPECT_EQ(s.step_ns, 500'000'000);
    EXPECT_FALSE(s.frames.empty());
  }
}

TEST_F(SharedData, Argoverse1Files) {
  core::ReadReport r;
  const core::Scene s = read_scene_file(at("argoverse1/data/1.csv"), std::nullopt, r);
  EXPECT_EQ(r.error_count, 0);
  EXPECT_GE(s.frames.size(), 15u);  // about 1 file in 15 is sampled at ~0.28 s, not 0.1 s
  EXPECT_LE(s.frames.back().index, 60);
  bool has_agent = false;
  for (const auto& [id, name] : s.source_ids) has_agent |= !name.empty();
  EXPECT_TRUE(has_agent);
}

TEST_F(SharedData, Argoverse2Sample) {
  core::ReadReport r;
  const auto scenes = read_dataset(at("argoverse2_sample"), std::nullopt, r);
  ASSERT_EQ(scenes.size(), 1u);
  EXPECT_EQ(r.error_count, 0);
  EXPECT_EQ(scenes[0].frames.size(), 110u);
}

TEST_F(SharedData, LyftScene) {
  core::ReadReport r;
  const auto scenes = read_dataset(at("lyft_single_scene"), std::nullopt, r);
  ASSERT_EQ(scenes.size(), 1u) << "the ego file is not an agents file";
  EXPECT_EQ(r.error_count, 0);
  const core::Scene& s = scenes[0];
  EXPECT_EQ(s.frames.size(), 248u);
  std::size_t lo = 1 << 30, hi = 0;
  for (const auto& f : s.frames) {
    lo = std::min(lo, f.agents.size());
    hi = std::max(hi, f.agents.size());
  }
  EXPECT_EQ(lo, 52u);
  EXPECT_EQ(hi, 145u);
}

}  // namespace
}  // namespace roadcast::data

// The map-based method (lanes/): arc-length paths, the fine centerline, the lateral quintic, the lanelet sequences and
// their shares at forks, and the predictor's modes: along the lane, into a neighbour where the line
// may be crossed (most likely once the agent drifts toward it), never across a solid line, split
// at a fork, narrowing with the road; standing agents standing, agents off the map or against the
// lane on constant velocity.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>

#include <gtest/gtest.h>

#include "inference/stream1_lanes.h"
#include "inference/stream1_predictor.h"
#include "inference/trajectory_predictor_factory.h"
#include "lanes/acceleration_fit.h"
#include "lanes/arc_path.h"
#include "lanes/fine_centerline.h"
#include "lanes/lane_sequences.h"
#include "lanes/lateral_quintic.h"
#include "lanes/map_based_predictor.h"
#include "map/centerline.h"
#include "map/lanelet_map.h"
#include "nn/model_file.h"
#include "osm_text.h"
#include "runtime/config_check.h"
#include "train/stream1_sample.h"

namespace roadcast::lanes {
namespace {

using map::OsmText;

TEST(ArcPath, PlacesPointsBySAndDAndProjectsThemBack) {
  const ArcPath path({{0, 0}, {10, 0}, {10, 0}, {10, 10}});
  EXPECT_DOUBLE_EQ(path.length_m(), 20.0) << "the repeated point dropped";
  const map::Point2 p = path.point_at(15.0, 2.0);  // 5 m up the second leg, 2 m to its left
  EXPECT_NEAR(p[0], 8.0, 1e-12);
  EXPECT_NEAR(p[1], 5.0, 1e-12);
  const ArcPath::Frenet back = path.project(p);
  EXPECT_NEAR(back.s_m, 15.0, 1e-12);
  EXPECT_NEAR(back.d_m, 2.0, 1e-12);
  const map::Point2 beyond = path.point_at(25.0, 0.0);
  EXPECT_NEAR(beyond[1], 15.0, 1e-12) << "straight on past the end";
  EXPECT_NEAR(path.project({-3.0, -1.0}).s_m, -3.0, 1e-12) << "and before the start";
  EXPECT_NEAR(path.heading_at(12.0), M_PI / 2, 1e-12);
  EXPECT_TRUE(ArcPath({{1, 1}, {1, 1}}).empty());
}

// Autoware's fine centerline: both bounds resampled at the same fractions of their lengths, every
// 5 m or closer, and the midpoints; lanelet2's rule zig-zags where a lanelet narrows.
TEST(FineCenterline, MidpointsOfBothBoundsResampledAlike) {
  // Narrowing symmetrically about y 6 over 10 m, the bounds of different point counts.
  const map::Polyline left = {{0, 12}, {10, 7.75}, {40, 7.75}}, right = {{0, 0}, {5, 2.125}, {10, 4.25}, {25, 4.25}, {40, 4.25}};
  const map::Polyline c = fine_centerline(left, right);
  ASSERT_GE(c.size(), 2u);
  EXPECT_DOUBLE_EQ(c.front()[0], 0.0);
  EXPECT_DOUBLE_EQ(c.back()[0], 40.0);
  for (std::size_t i = 0; i < c.size(); ++i) {
    EXPECT_NEAR(c[i][1], 6.0, 1e-9) << i;
    if (i > 0) {
      EXPECT_LE(map::distance_m(c[i - 1], c[i]), 5.0 + 1e-9) << i;
    }
  }
  double zig_zag_m = 0;
  for (const map::Point2& p : map::centerline_of(left, right)) zig_zag_m = std::max(zig_zag_m, std::abs(p[1] - 6.0));
  EXPECT_GT(zig_zag_m, 1.0) << "lanelet2's rule pairs points across the narrowing";
  EXPECT_TRUE(fine_centerline({{0, 0}}, right).empty());
}

TEST(LateralQuintic, JoinsTheCenterlineSmoothlyByItsTime) {
  const LateralQuintic q(1.5, 0.4, 2.0);
  EXPECT_DOUBLE_EQ(q.offset_m(0.0), 1.5);
  EXPECT_NEAR(q.offset_m(2.0), 0.0, 1e-12);
  EXPECT_EQ(q.offset_m(3.0), 0.0);
  const double h = 1e-5;
  EXPECT_NEAR((q.offset_m(h) - q.offset_m(0.0)) / h, 0.4, 1e-3) << "leaves at its lateral speed";
  EXPECT_NEAR((q.offset_m(2.0) - q.offset_m(2.0 - h)) / h, 0.0, 1e-3) << "arrives without one";
  for (double t = 0; t <= 2.0; t += 0.1) EXPECT_LE(std::abs(q.offset_m(t)), 1.7) << t;
}

// Lanes of 50 m along x, 3.5 m wide: A (y 0 to 3.5) then B; C left of A across a dashed line; D
// right of A across a solid one. From B the road forks into B1 (on along x) and B2 (turning up).
OsmText road_with_fork_text() {
  OsmText t;
  for (int i = 0; i < 3; ++i)
    t.node(1 + i, 50.0 * i, 7.0).node(11 + i, 50.0 * i, 3.5).node(21 + i, 50.0 * i, 0.0).node(31 + i, 50.0 * i, -3.5);
  t.node(14, 150, 3.5).node(24, 150, 0.0).node(15, 120, 40).node(25, 124, 40);
  t.way(100, {1, 2}).way(101, {11, 12}, "line_thin", "dashed").way(102, {21, 22}).way(103, {12, 13}).way(104, {22, 23}).way(105, {31, 32});
  t.way(106, {13, 14}).way(107, {23, 24}).way(108, {13, 15}).way(109, {23, 25});
  t.lanelet(200, 101, 102).lanelet(201, 103, 104).lanelet(202, 100, 101).lanelet(203, 102, 105);
  t.lanelet(204, 106, 107).lanelet(205, 108, 109);
  return t;
}

// A parabola through the track is its acceleration exactly, along the heading given; too few
// steps give none; on noise alone the estimate shrinks with a tighter prior.
TEST(AccelerationFit, AParabolaIsFittedExactlyAndNoiseIsShrunk) {
  forecast::Track t;
  for (int i = 0; i < 6; ++i) {
    const double s = 0.1 * (i - 5);
    t.push_back({i * 100'000'000LL, 3.0 + 0.6 * (8.0 * s + 0.75 * s * s), -1.0 + 0.8 * (8.0 * s + 0.75 * s * s)});
  }
  EXPECT_NEAR(fitted_acceleration_mps2(t, 5, {4.8, 6.4}, 0.5), 1.5, 1e-9) << "along (0.6, 0.8), 1.5 m/s^2";
  EXPECT_NEAR(fitted_acceleration_mps2(t, 5, {-4.8, -6.4}, 0.5), -1.5, 1e-9) << "against the heading";
  EXPECT_EQ(fitted_acceleration_mps2(t, 2, {4.8, 6.4}, 0.5), 0.0);
  EXPECT_EQ(fitted_acceleration_mps2(t, 6, {4.8, 6.4}, 0.5), 0.0) << "a track one sample short";
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 0.1);
  double wide = 0, tight = 0;
  for (int trial = 0; trial < 200; ++trial) {
    forecast::Track noisy;
    for (int i = 0; i < 6; ++i) noisy.push_back({i * 100'000'000LL, 10.0 * 0.1 * i + noise(rng), noise(rng)});
    wide += std::abs(fitted_acceleration_mps2(noisy, 5, {10, 0}, 1e6));
    tight += std::abs(fitted_acceleration_mps2(noisy, 5, {10, 0}, 0.5));
  }
  EXPECT_GT(wide / 200, 2.0) << "10 cm of noise over 0.5 s: its parabola's acceleration is metres a second squared";
  EXPECT_LT(tight, 0.2 * wide);
}

config::MapProjector local_projector() {
  config::MapProjector local;
  local.set_type(config::MapProjector::LOCAL);
  return local;
}

map::LaneletMap road_with_fork() {
  return map::build_lanelet_map(map::parse_osm(road_with_fork_text().str(), "fork.osm"), map::MapProjector(local_projector()), 1e5);
}

TEST(LaneSequences, SplitTheirShareAtEveryForkAndStopAtTheReach) {
  const map::LaneletMap m = road_with_fork();
  const auto short_reach = lane_sequences(m, 0, 50.0, 30.0, 16);
  ASSERT_EQ(short_reach.size(), 1u) << "A alone reaches 30 m";
  EXPECT_EQ(short_reach[0].lanelets, std::vector<std::size_t>{0});
  const auto long_reach = lane_sequences(m, 0, 50.0, 120.0, 16);
  ASSERT_EQ(long_reach.size(), 2u) << "A, B, then either branch";
  double total = 0;
  for (const LaneSequence& s : long_reach) {
    EXPECT_EQ(s.lanelets.size(), 3u);
    EXPECT_DOUBLE_EQ(s.share, 0.5);
    total += s.share;
  }
  EXPECT_DOUBLE_EQ(total, 1.0);
}

forecast::Track track_of(double x0, double y0, double vx, double vy, int samples = 11) {
  forecast::Track t;
  for (int i = 0; i < samples; ++i) t.push_back({i * 100'000'000LL, x0 + vx * 0.1 * i, y0 + vy * 0.1 * i});
  return t;
}

class MapBased : public ::testing::Test {
 protected:
  MapBasedPredictor predictor{std::make_shared<const MapLanes>(road_with_fork()), MapBasedParameters{}};
  forecast::TrajectoryRequest request;  // 30 steps of 0.1 s
};

// Lane paths are for vehicles: a pedestrian or cyclist on the same lane, at the same speed, gets
// constant velocity, named as such; a car or truck, or an agent of no known class, the lanes.
TEST_F(MapBased, OnlyVehiclesFollowTheLanes) {
  const forecast::Track on_lane = track_of(0, 1.75, 10, 0);
  const std::vector<core::AgentClass> classes = {core::AgentClass::kCar, core::AgentClass::kPedestrian, core::AgentClass::kCyclist,
                                                 core::AgentClass::kTruck};
  forecast::TrajectoryRequest with_classes = request;
  with_classes.classes = classes;
  const auto p = predictor.predict({&on_lane, &on_lane, &on_lane, &on_lane}, with_classes, {});
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0]->method, "map-based");
  EXPECT_EQ(p[1]->method.rfind("constant-velocity", 0), 0u) << p[1]->method;
  EXPECT_EQ(p[1]->modes.size(), 1u);
  EXPECT_EQ(p[2]->method.rfind("constant-velocity", 0), 0u) << p[2]->method;
  EXPECT_EQ(p[3]->method, "map-based");
  EXPECT_EQ(predictor.predict({&on_lane}, request, {})[0]->method, "map-based") << "no class known: the lanes";
}

TEST_F(MapBased, AnAgentInItsLaneFollowsItAndMayChangeOnlyWhereTheLineAllows) {
  const auto p = predictor.predict_one(track_of(0, 1.75, 10, 0), request);  // at x 10, mid-lane, 10 m/s
  ASSERT_TRUE(p);
  EXPECT_EQ(p->method, "map-based");
  ASSERT_EQ(p->modes.size(), 2u) << "lane follow, and a change to C across the dashed line; none to D across the solid one";
  double total = 0;
  for (const auto& m : p->modes) total += m.probability;
  EXPECT_NEAR(total, 1.0, 1e-12);
  const auto& follow = p->modes[0].steps;
  EXPECT_GT(p->modes[0].probability, 0.8);
  for (std::size_t s = 0; s < follow.size(); ++s) {
    EXPECT_NEAR(follow[s].mean_y_m, 1.75, 1e-9) << s;
    EXPECT_NEAR(follow[s].mean_x_m, 10.0 + 10.0 * 0.1 * static_cast<double>(s + 1), 1e-9) << s;
  }
  EXPECT_NEAR(p->modes[1].steps.back().mean_y_m, 5.25, 1e-9) << "the change ends on C's centerline";
  EXPECT_GT(follow[0].sigma_x_m, 0.0);
  EXPECT_GT(follow.back().sigma_x_m, follow[0].sigma_x_m) << "the spread grows along the path";
}

TEST_F(MapBased, ADriftTowardALineThatMayBeCrossedMakesTheChangeMostLikely) {
  const auto p = predictor.predict_one(track_of(0, 1.75, 10, 1.0), request);  // 1 m/s to the left
  ASSERT_TRUE(p);
  ASSERT_EQ(p->modes.size(), 2u);
  EXPECT_GT(p->modes[0].steps.back().mean_y_m, 4.0) << "the most likely mode ends in C";
  const auto toward_solid = predictor.predict_one(track_of(0, 1.75, 10, -1.0), request);  // toward D, across a solid line
  ASSERT_TRUE(toward_solid);
  EXPECT_NEAR(toward_solid->modes[0].steps.back().mean_y_m, 1.75, 1e-9) << "no change across a solid line: back onto A";
}

TEST_F(MapBased, AForkSplitsTheModesAndEachFollowsItsBranch) {
  const auto p = predictor.predict_one(track_of(60, 1.75, 15, 0), request);  // on B, 40 m before the fork, 15 m/s
  ASSERT_TRUE(p);
  ASSERT_EQ(p->modes.size(), 2u) << "B1 and B2; B has no neighbours";
  EXPECT_NEAR(p->modes[0].probability, 0.5, 1e-9);
  const double y0 = p->modes[0].steps.back().mean_y_m, y1 = p->modes[1].steps.back().mean_y_m;
  EXPECT_GT(std::max(y0, y1), 10.0) << "one branch turns up";
  EXPECT_NEAR(std::min(y0, y1), 1.75, 1e-9) << "the other goes on";
  // Asked for one mode, it lays out only the likelier, whose share is still of both.
  forecast::TrajectoryRequest one = request;
  one.modes = 1;
  const auto first = predictor.predict_one(track_of(60, 1.75, 15, 0), one);
  ASSERT_TRUE(first);
  ASSERT_EQ(first->modes.size(), 1u);
  EXPECT_EQ(first->modes[0].probability, p->modes[0].probability);
  EXPECT_EQ(first->modes[0].steps.back().mean_y_m, y0);
  // Asked for some steps only (as stream 1's lanes), its modes hold those, as the whole forecast has them.
  const std::vector<std::size_t> some{2, 17, 29};
  const auto sampled = predictor.predict_one(track_of(60, 1.75, 15, 0), request, true, some);
  ASSERT_TRUE(sampled);
  ASSERT_EQ(sampled->modes.size(), 2u);
  for (std::size_t m = 0; m < 2; ++m) {
    ASSERT_EQ(sampled->modes[m].steps.size(), some.size());
    for (std::size_t i = 0; i < some.size(); ++i) {
      EXPECT_EQ(sampled->modes[m].steps[i].mean_x_m, p->modes[m].steps[some[i]].mean_x_m);
      EXPECT_EQ(sampled->modes[m].steps[i].mean_y_m, p->modes[m].steps[some[i]].mean_y_m);
      EXPECT_EQ(sampled->modes[m].steps[i].sigma_x_m, p->modes[m].steps[some[i]].sigma_x_m);
    }
  }
  EXPECT_THROW(predictor.predict_one(track_of(60, 1.75, 15, 0), request, true, {17, 2}), std::invalid_argument);
  EXPECT_THROW(predictor.predict_one(track_of(60, 1.75, 15, 0), request, true, {30}), std::invalid_argument);
}

// C ends at x 50 with no successor: a path along it says which steps go on past the lane graph's
// end, and one that changes into A, which goes on, has none.
TEST_F(MapBased, APathSaysWhereTheLanesEnd) {
  const auto p = predictor.predict_one(track_of(19.95, 5.25, 10, 0), request);  // at x 29.95 on C, 10 m/s: 20.05 m of lane ahead
  ASSERT_TRUE(p);
  ASSERT_EQ(p->modes.size(), 2u) << "along C, and a change into A";
  const forecast::TrajectoryMode& along_c = p->modes[0];
  EXPECT_NEAR(along_c.steps.back().mean_y_m, 5.25, 1e-9);
  EXPECT_EQ(along_c.steps_past_lanes, 10u);
  EXPECT_NEAR(along_c.steps[19].mean_x_m, 49.95, 1e-6) << "the last step on the lanes, 5 cm before C's end";
  EXPECT_EQ(p->modes[1].steps_past_lanes, 0u);
  EXPECT_EQ(predictor.predict_one(track_of(0, 1.75, 10, 0), request)->modes[0].steps_past_lanes, 0u);
}

// An agent 0.5 m inside C's left edge (y 7), drifting toward it at 0.5 m/s: the lateral quintic
// would carry it on toward the edge before bringing it back; the path stays no nearer to the edge
// than the agent is.
TEST_F(MapBased, APathNearABoundGoesNoNearerToIt) {
  const auto p = predictor.predict_one(track_of(0, 6.0, 10, 0.5), request);  // at x 10, y 6.5
  ASSERT_TRUE(p);
  bool along_c = false;
  for (const forecast::TrajectoryMode& mode : p->modes) {
    double highest_m = 0.0;
    for (std::size_t s = 0; s < mode.steps.size(); ++s) highest_m = std::max(highest_m, mode.steps[s].mean_y_m);
    EXPECT_LE(highest_m, 6.5 + 1e-9);
    along_c = along_c || mode.steps.back().mean_y_m > 4.0;
  }
  EXPECT_TRUE(along_c) << "a mode follows C";
}

// An agent speeding up at 1 m/s^2 keeps its acceleration along the lane for acceleration_s (2 s),
// then the speed it reached; one slowing down stops and stays stopped; a track's noise is not
// taken for acceleration.
TEST_F(MapBased, AlongItsLaneAnAgentKeepsItsAccelerationForAWhile) {
  const auto track_of_speed = [](double speed_mps, double a_mps2, double noise_m = 0.0) {
    forecast::Track t;  // at its last sample at x 10 and speed_mps
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0.0, 1.0);
    for (int i = 0; i < 11; ++i) {
      const double s = 0.1 * (i - 10);
      t.push_back({i * 100'000'000LL, 10.0 + speed_mps * s + 0.5 * a_mps2 * s * s + noise_m * noise(rng), 1.75});
    }
    return t;
  };
  const auto faster = predictor.predict_one(track_of_speed(10.0, 1.0), request);
  ASSERT_TRUE(faster);
  // 9.9 m/s over the last two steps; 1 m/s^2 for 2 s, then 11.9 m/s.
  EXPECT_NEAR(faster->modes[0].steps.back().mean_x_m - 10.0, 9.9 * 2 + 0.5 * 1.0 * 4 + 11.9 * 1, 1e-6);
  const auto slower = predictor.predict_one(track_of_speed(5.0, -3.0), request);
  ASSERT_TRUE(slower);
  const double speed = 5.0 + 3.0 * 0.1;  // 5.3 m/s over the last two steps: stopped after 1.77 s
  EXPECT_NEAR(slower->modes[0].steps.back().mean_x_m - 10.0, speed * speed / (2 * 3.0), 1e-6) << "stopped, not backwards";
  // 10 cm of noise on a track at constant speed: taken as it is, the parabola's acceleration.
  MapBasedParameters trusting;
  trusting.acceleration_sigma_mps2 = 1e6;
  const MapBasedPredictor believes_it(std::make_shared<const MapLanes>(road_with_fork()), trusting);
  const forecast::Track noisy = track_of_speed(10.0, 0.0, 0.1);
  const double chord_mps = (noisy.back().x_m - noisy[8].x_m) / 0.2, constant_m = noisy.back().x_m + chord_mps * 3.0;
  const double shrunk_m = predictor.predict_one(noisy, request)->modes[0].steps.back().mean_x_m;
  const double believed_m = believes_it.predict_one(noisy, request)->modes[0].steps.back().mean_x_m;
  EXPECT_GT(std::abs(believed_m - constant_m), 1.0);
  EXPECT_LT(std::abs(shrunk_m - constant_m), 0.5 * std::abs(believed_m - constant_m));
}

// At the fork an agent already turning up takes the branch that turns up: its own motion weighs
// the branches.
TEST_F(MapBased, AnAgentsOwnTurnTellsTheBranchesOfAForkApart) {
  forecast::Track turning;
  const double turn_rate = 1.0, speed = 10.0;  // rad/s to the left, m/s
  for (int i = 0; i < 11; ++i) {
    const double t = -0.1 * (10 - i), h = turn_rate * t;  // heading 0 now, turning left
    turning.push_back({i * 100'000'000LL, 98.0 + speed / turn_rate * std::sin(h), 1.75 + speed / turn_rate * (1 - std::cos(h))});
  }
  const auto p = predictor.predict_one(turning, request);
  ASSERT_TRUE(p);
  ASSERT_EQ(p->modes.size(), 2u);
  EXPECT_GT(p->modes[0].probability, 0.6);
  EXPECT_GT(p->modes[0].steps.back().mean_y_m, 10.0) << "the most likely mode turns up with it";
}

// A lanelet 12 m wide (a two-lane road drawn as one, or a roundabout's entry) narrowing to one
// lane of 3.5 m: an agent 4 m left of the wide one's centerline keeps its offset there, and its
// path narrows with the road into the lane, smoothly, never outside the bounds.
TEST(MapBasedNarrowing, AnOffsetKeptInAWideLaneletNarrowsWithTheRoad) {
  OsmText t;
  t.node(1, 0, 12).node(2, 40, 12).node(3, 0, 0).node(4, 40, 0);
  t.node(5, 50, 7.75).node(6, 50, 4.25).node(7, 80, 7.75).node(8, 80, 4.25);
  t.way(10, {1, 2}).way(11, {3, 4}).way(12, {2, 5, 7}).way(13, {4, 6, 8});
  t.lanelet(20, 10, 11).lanelet(21, 12, 13);
  const auto lanes = std::make_shared<const MapLanes>(
      map::build_lanelet_map(map::parse_osm(t.str(), "narrowing.osm"), map::MapProjector(local_projector()), 1e5));
  const MapBasedPredictor predictor(lanes, MapBasedParameters{});
  const auto p = predictor.predict_one(track_of(0, 10, 15, 0), forecast::TrajectoryRequest{});  // at x 15, y 10, 15 m/s
  ASSERT_TRUE(p);
  ASSERT_EQ(p->method, "map-based");
  const auto& steps = p->modes[0].steps;
  EXPECT_NEAR(steps[0].mean_y_m, 10.0, 0.05) << "the offset kept in the wide lanelet";
  for (std::size_t s = 0; s < steps.size(); ++s) {
    const double x = steps[s].mean_x_m, y = steps[s].mean_y_m;
    // The bounds: y 0 to 12 up to x 40, then straight to 4.25 and 7.75 at x 50, and on.
    const double f = std::clamp((x - 40.0) / 10.0, 0.0, 1.0);
    EXPECT_LE(y, 12.0 - f * (12.0 - 7.75) + 1e-9) << "step " << s << " at x " << x;
    EXPECT_GE(y, 0.0 + f * 4.25 - 1e-9) << "step " << s << " at x " << x;
  }
  EXPECT_GT(steps.back().mean_x_m, 55.0) << "the path reaches well into the narrow lanelet";
  // The offset settles where the path is when the quintic has joined it (x 45, in the taper): so
  // the path moves toward the lane before the road narrows, not only where it does.
  double y_before_m = 0;
  for (std::size_t s = 0; s < steps.size() && steps[s].mean_x_m < 40.0; ++s) y_before_m = steps[s].mean_y_m;
  EXPECT_LT(y_before_m, 9.0) << "at the start of the taper";
}

TEST_F(MapBased, StandingAgentsStandAndAgentsOffTheMapOrAgainstTheLaneGoOnConstantVelocity) {
  const auto standing = predictor.predict_one(track_of(20, 1.75, 0.1, 0), request);
  ASSERT_TRUE(standing);
  ASSERT_EQ(standing->modes.size(), 1u);
  EXPECT_NEAR(standing->modes[0].steps.back().mean_x_m, 20.1, 1e-9) << "where it stands";
  const auto off = predictor.predict_one(track_of(0, 60, 10, 0), request);
  ASSERT_TRUE(off);
  EXPECT_EQ(off->method, "constant-velocity-k2");
  EXPECT_NEAR(off->modes[0].steps.back().mean_x_m, 10.0 + 30.0, 1e-9);
  const auto against = predictor.predict_one(track_of(40, 1.75, -10, 0), request);
  ASSERT_TRUE(against);
  EXPECT_EQ(against->method, "constant-velocity-k2") << "no lanelet runs its way";
  EXPECT_FALSE(predictor.predict_one(track_of(0, 1.75, 10, 0, 2), request)) << "too short a track";
}

// Every parameter of the config reaches the method by its own name: the config's defaults are the
// method's.
TEST(TrajectoryPredictorFactory, MapBasedConfigDefaultsAreTheMethodsParameterByParameter) {
  const MapBasedParameters got = inference::map_based_parameters(config::MapBasedConfig()), want;
  EXPECT_EQ(got.velocity_steps, want.velocity_steps);
  const std::vector<std::pair<double, double>> pairs = {{got.min_moving_speed_mps, want.min_moving_speed_mps},
                                                        {got.search_radius_m, want.search_radius_m},
                                                        {got.max_heading_difference_rad, want.max_heading_difference_rad},
                                                        {got.lateral_sigma_m, want.lateral_sigma_m},
                                                        {got.heading_sigma_rad, want.heading_sigma_rad},
                                                        {got.reach_margin_m, want.reach_margin_m},
                                                        {got.lane_follow_join_s, want.lane_follow_join_s},
                                                        {got.lane_change_s, want.lane_change_s},
                                                        {got.lane_change_detection_s, want.lane_change_detection_s},
                                                        {got.min_lateral_speed_mps, want.min_lateral_speed_mps},
                                                        {got.detected_lane_change_weight, want.detected_lane_change_weight},
                                                        {got.undetected_lane_change_weight, want.undetected_lane_change_weight},
                                                        {got.motion_consistency_s, want.motion_consistency_s},
                                                        {got.motion_consistency_sigma_m, want.motion_consistency_sigma_m},
                                                        {got.merge_distance_m, want.merge_distance_m},
                                                        {got.lane_half_width_m, want.lane_half_width_m},
                                                        {got.bound_margin_m, want.bound_margin_m},
                                                        {got.min_mode_probability, want.min_mode_probability},
                                                        {got.acceleration_s, want.acceleration_s},
                                                        {got.max_acceleration_mps2, want.max_acceleration_mps2},
                                                        {got.acceleration_sigma_mps2, want.acceleration_sigma_mps2},
                                                        {got.sigma0_m, want.sigma0_m},
                                                        {got.sigma_growth_mps, want.sigma_growth_mps}};
  for (std::size_t i = 0; i < pairs.size(); ++i) EXPECT_EQ(pairs[i].first, pairs[i].second) << "parameter " << i;
  EXPECT_EQ(got.max_modes, want.max_modes);
  EXPECT_EQ(got.acceleration_steps, want.acceleration_steps);
}

// The trajectory service's config: MAP_BASED loads its map, relative to the config's folder; a map
// that cannot be used, or none, stops the service as a config error naming the file and element.
TEST(TrajectoryPredictorFactory, MapBasedLoadsTheConfigsMapAndABadOneIsAConfigError) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / ("map-based-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "fork.osm") << road_with_fork_text().str();
  OsmText broken = road_with_fork_text();
  broken.way(110, {1, 999}).lanelet(206, 110, 100);
  std::ofstream(dir / "broken.osm") << broken.str();
  config::TrajectoryServiceConfig c;
  c.set_predictor(config::TrajectoryServiceConfig::MAP_BASED);
  *c.mutable_map()->mutable_projector() = local_projector();
  EXPECT_THROW(inference::make_trajectory_predictor(c, dir.string()), runtime::ConfigError) << "no map";
  c.mutable_map()->set_path("fork.osm");
  const auto p = inference::make_trajectory_predictor(c, dir.string());
  EXPECT_EQ(p->method(), "map-based (constant-velocity-k2 off the map)");
  const forecast::Track t = track_of(0, 1.75, 10, 0);
  EXPECT_EQ(p->predict({&t}, {}, {}).at(0).value().method, "map-based");
  c.mutable_map()->set_path("broken.osm");
  try {
    inference::make_trajectory_predictor(c, dir.string());
    ADD_FAILURE() << "a broken map was taken";
  } catch (const runtime::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.osm:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("way 110: node 999 is not in the map"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

// A stream 1 model that reads lanes is served with the config's map, in place of the map-free
// model_path, and says so in its method; without a map the map-free model is served; a lanes model
// as model_path without a map, or a map-free one as lanes_model_path, stops the service at start.
TEST(TrajectoryPredictorFactory, ALanesModelRunsWithTheMapAndTheMapFreeOneWithout) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / ("lanes-model-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "fork.osm") << road_with_fork_text().str();
  inference::Stream1Geometry g;
  g.lane_paths = 2;
  inference::Stream1Model lanes_model(g, {8, 2, nn::DecoderKind::kDirect, 4}, 1);
  model::ModelFile file = lanes_model.to_file();
  file.set_model_id("with-lanes");
  nn::write_model_file((dir / "lanes.rcmodel").string(), file);
  config::TrajectoryServiceConfig c;
  c.set_lanes_model_path("lanes.rcmodel");
  EXPECT_EQ(inference::make_trajectory_predictor(c, dir.string())->method().find("with-lanes"), std::string::npos)
      << "no map: the map-free model_path (the shipped one)";
  c.mutable_map()->set_path("fork.osm");
  *c.mutable_map()->mutable_projector() = local_projector();
  const auto on_map = inference::make_trajectory_predictor(c, dir.string());
  EXPECT_NE(on_map->method().find("with-lanes on the map's lanes"), std::string::npos) << on_map->method();
  const forecast::Track t = track_of(0, 1.75, 10, 0, 31);
  EXPECT_EQ(on_map->predict({&t}, {}, {}).at(0).value().modes.size(), 2u);
  config::TrajectoryServiceConfig lanes_as_model;
  lanes_as_model.set_model_path("lanes.rcmodel");
  EXPECT_THROW(inference::make_trajectory_predictor(lanes_as_model, dir.string()), runtime::ConfigError) << "it needs a map";
  config::TrajectoryServiceConfig map_free_as_lanes = c;
  map_free_as_lanes.set_lanes_model_path(inference::default_stream1_model_path());
  EXPECT_THROW(inference::make_trajectory_predictor(map_free_as_lanes, dir.string()), runtime::ConfigError) << "it reads no lanes";
  std::filesystem::remove_all(dir);
}

// Stream 1's lanes are the map-based method's paths in the agent's frame, most likely first, each
// with a 1 and its probability; the slots beyond them, and every slot of a pedestrian or of an
// agent off the map, are zeros; mirroring a sample negates their y.
// 1 s observed, as INTERACTION's windows, and `paths` lane paths of `points` points.
inference::Stream1Geometry lanes_geometry(int paths, int points) {
  inference::Stream1Geometry g;
  g.observed_steps = 10;
  g.velocity_steps = 2;
  g.lane_paths = paths;
  g.lane_points = points;
  return g;
}

TEST(Stream1Lanes, AreTheMethodsPathsInTheAgentsFrame) {
  const inference::Stream1Geometry g = lanes_geometry(3, 10);
  const inference::Stream1Lanes lanes(std::make_shared<const MapLanes>(road_with_fork()), MapBasedParameters{});
  const auto observed_at = [&](double x0, double y0) {
    Eigen::Matrix2Xd m(2, g.observed_steps);
    for (int t = 0; t < g.observed_steps; ++t) m.col(t) << x0 + 1.0 * t, y0;  // 10 m/s along x
    return m;
  };
  const Eigen::Matrix2Xd on_a = observed_at(1, 1.75);
  inference::Stream1Observation o = inference::observe(on_a, g);
  ASSERT_EQ(o.lanes.size(), 3 * (2 + 20));
  EXPECT_TRUE(o.lanes.isZero()) << "zeros until a map fills them";
  lanes.add_to(o, on_a, g, true);
  const int slot = 2 + 2 * g.lane_points;
  EXPECT_EQ(o.lanes(0), 1.0);
  EXPECT_GT(o.lanes(1), 0.8) << "lane follow is the most likely";
  for (int q = 0; q < g.lane_points; ++q) {
    const double t_s = 0.1 * (inference::lane_point_step(g, q) + 1);
    EXPECT_NEAR(o.lanes(2 + 2 * q), 10.0 * t_s, 1e-6) << "point " << q << " ahead along the lane";
    EXPECT_NEAR(o.lanes(3 + 2 * q), 0.0, 1e-6) << "point " << q << " on the lane's centerline, where the agent is";
  }
  EXPECT_EQ(inference::lane_point_step(g, 9), 29);
  EXPECT_EQ(o.lanes(slot), 1.0) << "the change into C";
  EXPECT_NEAR(o.lanes(slot + 1) + o.lanes(1), 1.0, 1e-9);
  EXPECT_NEAR(o.lanes(2 * slot - 1), 3.5, 1e-6) << "it ends on C's centerline, 3.5 m to the left";
  EXPECT_TRUE(o.lanes.segment(2 * slot, slot).isZero()) << "two paths: the third slot stays empty";

  train::Stream1Sample sample{o, Eigen::Matrix2Xd::Zero(2, g.predicted_steps)};
  const train::Stream1Sample m = train::mirrored(sample, g);
  EXPECT_NEAR(m.observation.lanes(2 * slot - 1), -3.5, 1e-6) << "mirrored, C lies to the right";
  EXPECT_EQ(m.observation.lanes(slot + 1), o.lanes(slot + 1)) << "probabilities are not lateral";
  // The lanes' scale: per point, one RMS over both axes and every path there is, no offset.
  const inference::Stream1Normalization n = train::fit_normalization({sample, m}, g);
  EXPECT_TRUE(n.lane_mean.isZero()) << "an empty slot's zeros stay zeros";
  EXPECT_EQ(n.lane_std(0), 1.0);
  EXPECT_EQ(n.lane_std(1), 1.0) << "presence and probability as they are";
  const double last_rms = std::sqrt((o.lanes.segment<2>(slot - 2).squaredNorm() + o.lanes.segment<2>(2 * slot - 2).squaredNorm()) /
                                    4);  // two paths, each twice
  EXPECT_NEAR(n.lane_std(slot - 2), last_rms, 1e-9);
  EXPECT_EQ(n.lane_std(slot - 1), n.lane_std(slot - 2)) << "x and y alike";
  EXPECT_EQ(n.lane_std(2 * slot - 1), n.lane_std(slot - 1)) << "every slot alike";

  inference::Stream1Observation pedestrian = inference::observe(on_a, g);
  lanes.add_to(pedestrian, on_a, g, false);
  EXPECT_TRUE(pedestrian.lanes.isZero()) << "a pedestrian follows no lane";
  const Eigen::Matrix2Xd off = observed_at(1, 100);
  inference::Stream1Observation off_map = inference::observe(off, g);
  lanes.add_to(off_map, off, g, true);
  EXPECT_TRUE(off_map.lanes.isZero()) << "off the map: no lane";
}

// A model that reads lanes, served with the map, reads them as the training samples made them:
// its forecast equals the training forward's on the same observation; without the map it sees
// zeros, and forecasts otherwise.
TEST(Stream1Lanes, ServedFromTheMapAsTrained) {
  const inference::Stream1Geometry g = lanes_geometry(2, 5);
  auto map = std::make_shared<const MapLanes>(road_with_fork());
  const inference::Stream1Lanes lanes(map, MapBasedParameters{});
  inference::Stream1Model model(g, {16, 3, nn::DecoderKind::kDirect, 8}, 3);
  for (nn::Parameter* p : model.parameters()) {
    if (p->name.find("head.") != std::string::npos) p->value.setRandom();  // the heads start blind to the lanes
  }
  forecast::Track track;
  Eigen::Matrix2Xd observed(2, g.observed_steps);
  for (int t = 0; t < g.observed_steps; ++t) {
    observed.col(t) << 1.0 + 1.0 * t, 1.75 + 0.05 * t;
    track.push_back({t * 100'000'000LL, observed(0, t), observed(1, t)});
  }
  data::TrajectoryWindow w;
  w.observed_m = observed;
  w.future_m = Eigen::Matrix2Xd::Zero(2, g.predicted_steps);
  const auto samples = train::make_stream1_samples({w}, g, [&](const data::TrajectoryWindow&) { return &lanes; });
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_FALSE(samples[0].observation.lanes.isZero());
  const auto expected = model.forward({&samples[0].observation});
  const Eigen::VectorXd logits = model.mode_logits().col(0);
  const model::ModelFile file = model.to_file();
  inference::Stream1Predictor with_map(inference::Stream1Model::from_file(file), "lanes", map);
  inference::Stream1Predictor without_map(inference::Stream1Model::from_file(file), "lanes");
  const forecast::TrajectoryRequest request;
  const auto served = with_map.predict({&track}, request, {}).at(0).value();
  Eigen::Index best = 0;
  logits.maxCoeff(&best);
  const auto agent_frame_mean = [&](int step) {
    return samples[0].observation.frame.to_world(expected[static_cast<std::size_t>(step)].col(0).segment<2>(5 * best));
  };
  EXPECT_NEAR(served.modes[0].steps[29].mean_x_m, agent_frame_mean(29).x(), 1e-3);
  EXPECT_NEAR(served.modes[0].steps[29].mean_y_m, agent_frame_mean(29).y(), 1e-3);
  const auto blind = without_map.predict({&track}, request, {}).at(0).value();
  double apart = 0;
  for (std::size_t m = 0; m < blind.modes.size(); ++m)
    apart += std::abs(blind.modes[m].steps[29].mean_x_m - served.modes[m].steps[29].mean_x_m);
  EXPECT_GT(apart, 1e-4) << "without the map it reads no lanes";
}

}  // namespace
}  // namespace roadcast::lanes

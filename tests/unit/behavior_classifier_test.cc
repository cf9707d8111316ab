#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "behavior/behavior_features.h"
#include "gradient_check.h"
#include "inference/behavior_classifier_model.h"
#include "nn/model_file.h"
#include "nn/softmax.h"

namespace roadcast::behavior {
namespace {
using inference::BehaviorClassifierModel;
using inference::FeatureScaling;
using inference::most_likely;

constexpr double kStepS = 0.1;
constexpr int kSteps = 20;

// A track at constant speed along a straight line from (x0, y0) in direction heading_rad.
ObservedTrack straight(core::AgentId id, double x0, double y0, double speed_mps, double heading_rad = 0.0, double length_m = 4.0) {
  ObservedTrack t{id, core::AgentClass::kCar, length_m, Eigen::Matrix2Xd(2, kSteps)};
  for (int k = 0; k < kSteps; ++k) {
    const double s = speed_mps * kStepS * (k - (kSteps - 1));  // the last column at (x0, y0)
    t.positions_m.col(k) << x0 + s * std::cos(heading_rad), y0 + s * std::sin(heading_rad);
  }
  return t;
}

// A track on a circle of radius r (counter-clockwise), ending at angle end_rad.
ObservedTrack on_circle(core::AgentId id, double r, double end_rad, double speed_mps) {
  ObservedTrack t{id, core::AgentClass::kCar, 4.0, Eigen::Matrix2Xd(2, kSteps)};
  for (int k = 0; k < kSteps; ++k) {
    const double a = end_rad + speed_mps * kStepS * (k - (kSteps - 1)) / r;
    t.positions_m.col(k) << r * std::cos(a), r * std::sin(a);
  }
  return t;
}

// The features of tracks[i] among all of them.
Eigen::VectorXd features_of(const std::vector<ObservedTrack>& tracks, int i) {
  const Eigen::MatrixXd all = behavior_features(tracks, FeatureGeometry{});
  EXPECT_EQ(all.cols(), static_cast<Eigen::Index>(tracks.size()));
  return all.col(i);
}

double feature(const Eigen::VectorXd& f, std::string_view name) {
  const auto& names = behavior_feature_names();
  const auto it = std::find(names.begin(), names.end(), name);
  EXPECT_NE(it, names.end()) << name;
  return f(it - names.begin());
}

TEST(BehaviorFeatures, HeadwayToTheLeaderAndSpeedAgainstTheLaneAndTheFlow) {
  // Me at 20 m/s; my leader 40 m ahead at 16 m/s; a car in the next lane at 28 m/s; one coming the
  // other way (not traffic flow, but within mu: a neighbour).
  const std::vector<ObservedTrack> tracks = {straight(1, 0, 0, 20), straight(2, 40, 0, 16), straight(3, 8, 3.5, 28),
                                             straight(4, 5, -3.5, 20, M_PI)};
  const Eigen::VectorXd f = features_of(tracks, 0);
  ASSERT_EQ(f.size(), static_cast<Eigen::Index>(kBehaviorFeatureCount));
  EXPECT_NEAR(feature(f, "time_headway_s"), (40.0 - 4.0) / 20.0, 1e-9) << "bumper to bumper over my speed";
  EXPECT_EQ(feature(f, "has_leader"), 1);
  EXPECT_NEAR(feature(f, "closing_speed_mps"), 4.0, 1e-9);
  EXPECT_NEAR(feature(f, "speed_vs_lane"), (20.0 - 16.0) / 16.0, 1e-9) << "the lane holds me and my leader only";
  EXPECT_NEAR(feature(f, "speed_vs_flow"), (20.0 - 22.0) / 22.0, 1e-9) << "the flow: both same-direction cars";
  EXPECT_NEAR(feature(f, "speed_vs_neighbours"), (20.0 - 24.0) / 24.0, 1e-9) << "within 10 m: cars 3 and 4";
  EXPECT_NEAR(feature(f, "log1p_neighbours"), std::log(3.0), 1e-12);
  EXPECT_NEAR(feature(f, "acceleration_mps2"), 0.0, 1e-9);
  EXPECT_NEAR(feature(f, "lateral_shift_m"), 0.0, 1e-9);
  EXPECT_EQ(feature(f, "class_car"), 1);

  const Eigen::VectorXd leader = features_of(tracks, 1);
  EXPECT_EQ(feature(leader, "has_leader"), 0);
  EXPECT_EQ(feature(leader, "time_headway_s"), 10.0) << "no leader: the cap";
}

TEST(BehaviorFeatures, OneLaneOnACurveIsNeitherALaneChangeNorTwoLanes) {
  // Radius 300 m: 50 m along the arc, the chord is 4 m off my heading, more than a lane.
  const std::vector<ObservedTrack> tracks = {on_circle(1, 300, 0.0, 25), on_circle(2, 300, 50.0 / 300, 25)};
  const Eigen::VectorXd f = features_of(tracks, 0);
  EXPECT_EQ(feature(f, "has_leader"), 1) << "the car 50 m ahead on the arc leads";
  EXPECT_NEAR(feature(f, "time_headway_s"), (2 * 300 * std::sin(25.0 / 300) - 4) / 25, 1e-3);
  EXPECT_LT(feature(f, "lateral_shift_m"), 0.05) << "following the curve";
  EXPECT_NEAR(feature(f, "speed_vs_lane"), 0.0, 1e-9);

  // Two lanes on that curve, 3.5 m apart, and a car changing from the outer to the inner one
  // within the window, against four cars keeping theirs (one ahead and one behind in each).
  std::vector<ObservedTrack> traffic = {on_circle(1, 300, 0.0, 25), on_circle(2, 300, 40.0 / 300, 24), on_circle(3, 296.5, -30.0 / 300, 26),
                                        on_circle(4, 296.5, 30.0 / 296.5, 25), on_circle(5, 300, -45.0 / 300, 25)};
  ObservedTrack& changing = traffic[0];
  for (int k = 0; k < kSteps; ++k) {
    const double p = static_cast<double>(k) / (kSteps - 1), shrink = 1.0 - 3.5 / 300 * p * p * (3 - 2 * p);
    changing.positions_m.col(k) *= shrink;
  }
  EXPECT_NEAR(feature(features_of(traffic, 0), "lateral_shift_m"), 3.5, 0.15);
  EXPECT_LT(feature(features_of(traffic, 1), "lateral_shift_m"), 0.3) << "the others kept their lanes";
  EXPECT_GT(feature(features_of({changing}, 0), "lateral_shift_m"), 1.0) << "alone: against its own track";
}

TEST(BehaviorFeatures, AccelerationAndBoundedRelativeSpeeds) {
  ObservedTrack accelerating{1, core::AgentClass::kTruck, 12.0, Eigen::Matrix2Xd(2, kSteps)};
  for (int k = 0; k < kSteps; ++k) {
    const double t = k * kStepS;
    accelerating.positions_m.col(k) << 10 * t + 0.5 * 2.0 * t * t, 0;
  }
  const std::vector<ObservedTrack> tracks = {accelerating, straight(2, 60, 0, 0.0)};  // a stopped car ahead
  const Eigen::VectorXd f = features_of(tracks, 0);
  EXPECT_NEAR(feature(f, "acceleration_mps2"), 2.0, 1e-6);
  EXPECT_EQ(feature(f, "class_truck"), 1);
  EXPECT_EQ(feature(f, "class_car"), 0);
  EXPECT_EQ(feature(f, "has_lane"), 0) << "a stopped car shows no heading: not traffic of my direction";
  EXPECT_LE(std::abs(feature(f, "speed_vs_neighbours")), 2.0);
  EXPECT_TRUE(f.allFinite());

  const std::vector<ObservedTrack> me_stopped = {straight(1, 0, 0, 0.0), straight(2, 30, 0, 25)};
  const Eigen::VectorXd g = features_of(me_stopped, 0);
  EXPECT_TRUE(g.allFinite()) << "no heading of my own: no flow, no leader, no NaN";
  EXPECT_EQ(feature(g, "has_flow"), 0);
}

TEST(BehaviorFeatures, RefusesTracksItCannotRead) {
  ObservedTrack shortTrack{1, core::AgentClass::kCar, 4.0, Eigen::Matrix2Xd::Zero(2, 3)};
  EXPECT_THROW(features_of({shortTrack}, 0), std::invalid_argument);
  ObservedTrack other = straight(2, 0, 0, 10);
  other.positions_m.conservativeResize(2, kSteps - 1);
  EXPECT_THROW(features_of({straight(1, 0, 0, 10), other}, 0), std::invalid_argument);
}

TEST(ObservedTracks, AgentsSeenOnEveryFrameOfTheWindowOnly) {
  core::Scene scene;
  scene.step_ns = 100'000'000;
  for (int k = 0; k < 6; ++k) {
    core::Frame f;
    f.index = k;
    f.agents.push_back({1, core::AgentClass::kCar, 1.0 * k, 0.0});
    if (k != 3) f.agents.push_back({2, core::AgentClass::kCyclist, 2.0 * k, 5.0});  // missing at frame 3
    if (k >= 2) f.agents.push_back({3, core::AgentClass::kCar, 3.0 * k, 9.0});      // appears at frame 2
    scene.frames.push_back(f);
  }
  const auto tracks = observed_tracks(scene, 5, 4);
  ASSERT_EQ(tracks.size(), 2u) << "agent 2 has a gap in frames 2..5";
  EXPECT_EQ(tracks[0].id, 1u);
  EXPECT_EQ(tracks[1].id, 3u);
  EXPECT_EQ(tracks[1].positions_m.col(0), Eigen::Vector2d(6.0, 9.0)) << "oldest first";
  EXPECT_EQ(tracks[1].positions_m.col(3), Eigen::Vector2d(15.0, 9.0));
  EXPECT_EQ(observed_tracks(scene, 5, 2).size(), 3u);
  EXPECT_TRUE(observed_tracks(scene, 2, 4).empty()) << "the window reaches before the scene";
}

FeatureScaling unit_scaling() {
  const auto n = static_cast<Eigen::Index>(kBehaviorFeatureCount);
  return {Eigen::VectorXd::Constant(n, 0.5), Eigen::VectorXd::Constant(n, 2.0)};
}

TEST(BehaviorClassifierModel, GradientsMatchCentralDifferences) {
  BehaviorClassifierModel model(5, kSteps, kStepS, unit_scaling(), 3);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> normal;
  const Eigen::MatrixXd x = Eigen::MatrixXd::NullaryExpr(static_cast<Eigen::Index>(kBehaviorFeatureCount), 6, [&] { return normal(rng); });
  const std::vector<int> labels = {0, 1, 2, 1, 1, 0};
  const std::vector<double> weights = {2.0, 0.5, 1.5};
  const auto loss = [&] {
    Eigen::MatrixXd d;
    return nn::cross_entropy(model.forward(x), labels, d, weights);
  };
  for (nn::Parameter* p : model.parameters()) p->zero_grad();
  Eigen::MatrixXd d;
  nn::cross_entropy(model.forward(x), labels, d, weights);
  model.backward(d);
  for (nn::Parameter* p : model.parameters()) EXPECT_LT(nn::worst_relative_error(p->value, p->grad, loss), 1e-6) << p->name;
  EXPECT_TRUE(model.probabilities(x).isApprox(nn::softmax(model.forward(x)))) << "the same network without caches";
}

TEST(BehaviorClassifierModel, FileRoundTripsAndRefusesOtherFeatures) {
  BehaviorClassifierModel model(4, kSteps, kStepS, unit_scaling(), 5);
  model::ModelFile file = model.to_file();
  file.set_model_id("b");
  const BehaviorClassifierModel back = BehaviorClassifierModel::from_file(nn::parse_model_file(
      [&] {
        model::ModelFile f = file;
        f.set_magic(nn::kModelMagic);
        f.set_format_version(nn::kModelFormatVersion);
        f.set_weights_checksum(nn::weights_checksum(f));
        return f.SerializeAsString();
      }(),
      "b.rcmodel"));
  const Eigen::MatrixXd x = Eigen::MatrixXd::Random(static_cast<Eigen::Index>(kBehaviorFeatureCount), 3);
  EXPECT_TRUE(back.probabilities(x).isApprox(model.probabilities(x), 1e-15));
  EXPECT_EQ(back.observed_steps(), kSteps);
  EXPECT_DOUBLE_EQ(back.step_s(), kStepS);

  const auto refused = [](const model::ModelFile& f) -> std::string {
    try {
      BehaviorClassifierModel::from_file(f);
    } catch (const std::runtime_error& e) {
      return e.what();
    }
    return "accepted";
  };
  model::ModelFile renamed = file;
  renamed.mutable_architecture()->set_input_names(9, "time_gap_s");
  EXPECT_NE(refused(renamed).find("input 9 is 'time_gap_s', this build computes 'time_headway_s'"), std::string::npos) << refused(renamed);
  model::ModelFile fewer = file;
  fewer.mutable_architecture()->mutable_input_names()->RemoveLast();
  EXPECT_NE(refused(fewer).find("17 inputs"), std::string::npos) << refused(fewer);
  model::ModelFile stream = file;
  stream.mutable_architecture()->set_kind("stream2-lstm-encoder-decoder");
  EXPECT_NE(refused(stream).find("not a behavior-mlp"), std::string::npos);
  model::ModelFile bad_scaling = file;
  bad_scaling.mutable_normalization()->set_input_std(3, 0.0);
  EXPECT_NE(refused(bad_scaling).find("positive spread"), std::string::npos) << refused(bad_scaling);
}

TEST(MostLikely, TheLargestProbabilitysLabel) {
  EXPECT_EQ(most_likely(Eigen::Vector3d(0.2, 0.5, 0.3)), BehaviorLabel::kNeutral);
  EXPECT_EQ(most_likely(Eigen::Vector3d(0.2, 0.3, 0.5)), BehaviorLabel::kUnderspeeding);
}

}  // namespace
}  // namespace roadcast::behavior

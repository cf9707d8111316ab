#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>

#include <unistd.h>

#include <gtest/gtest.h>

#include "behavior/behavior_features.h"
#include "data/dataset_selection.h"
#include "data/split_overlap.h"
#include "eval/behavior_evaluation.h"
#include "eval/challenge_miss.h"
#include "eval/constant_velocity_fit.h"
#include "eval/eval_markdown.h"
#include "eval/spread_fit.h"
#include "eval/svg_line_plot.h"
#include "eval/trajectory_evaluation.h"
#include "eval/trajectory_scorer.h"
#include "eval/window_groups.h"
#include "forecast/constant_velocity_predictor.h"

namespace roadcast::eval {
namespace {

constexpr std::int64_t kStep = 100'000'000;

// One agent per scene moving at constant velocity, with optional position noise.
core::Scene moving_agent(int frames, double vx, double noise_m, std::uint64_t seed) {
  core::Scene s;
  s.name = "line-" + std::to_string(seed);
  s.step_ns = kStep;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, noise_m > 0 ? noise_m : 1.0);
  for (int k = 0; k < frames; ++k) {
    core::Frame f;
    f.stamp_ns = k * kStep;
    f.index = k;
    core::Agent a;
    a.id = 1;
    a.x_m = vx * 0.1 * k + (noise_m > 0 ? n(rng) : 0.0);
    a.y_m = noise_m > 0 ? n(rng) : 0.0;
    f.agents.push_back(a);
    s.frames.push_back(f);
  }
  return s;
}

TEST(TrajectoryScorer, MetresAgainstTheTruthAsRecorded) {
  TrajectoryScorer scorer(2, 0.1, 2.0);
  Eigen::Matrix2Xd truth(2, 2);
  truth << 0, 0, 0, 0;
  // Step 1 off by 1.9 sigma (inside 2 sigma), step 2 off by 3 m with sigma 1 (outside, a miss).
  const auto one_mode = [](std::vector<forecast::GaussianStep> steps) { return std::vector<forecast::TrajectoryMode>{{1.0, steps}}; };
  scorer.add(one_mode({{1.9, 0, 1, 1, 0}, {3, 0, 1, 1, 0}}), truth);
  scorer.add(one_mode({{0, 0, 1, 1, 0}, {0, 1, 1, 1, 0}}), truth);
  const report::MethodScore m = scorer.score("x", "baseline");
  EXPECT_EQ(m.windows(), 2u);
  EXPECT_NEAR(m.ade_m(), (1.9 + 3 + 0 + 1) / 4, 1e-12);
  EXPECT_NEAR(m.fde_m(), (3 + 1) / 2.0, 1e-12);
  ASSERT_EQ(m.rmse_m_size(), 2);
  EXPECT_NEAR(m.rmse_m(0), std::sqrt(1.9 * 1.9 / 2), 1e-12);
  EXPECT_NEAR(m.rmse_m(1), std::sqrt((9 + 1) / 2.0), 1e-12);
  EXPECT_NEAR(m.coverage_2sigma(), 3.0 / 4.0, 1e-12);
  EXPECT_NEAR(m.miss_rate(), 0.5, 1e-12);
  // Standard normal at its mean: log(2 pi).
  EXPECT_NEAR(gaussian_nll({0, 0, 1, 1, 0}, 0, 0), std::log(2 * M_PI), 1e-12);
  double m2 = 0;
  gaussian_nll({0, 0, 2, 1, 0.5}, 2, 1, &m2);
  EXPECT_NEAR(m2, (1 + 1 - 2 * 0.5) / 0.75, 1e-12);
  EXPECT_THROW(scorer.add(one_mode({{0, 0, 1, 1, 0}}), truth), std::invalid_argument);
  EXPECT_THROW(scorer.add({}, truth), std::invalid_argument);
  ASSERT_EQ(m.top_k_size(), 2);
  EXPECT_NEAR(m.top_k(1).min_fde_m(), m.fde_m(), 1e-12) << "one mode: its top 6 is itself";
  EXPECT_NEAR(m.top_k(1).brier_min_fde_m(), m.fde_m(), 1e-12) << "probability 1: no Brier penalty";
}

// Two modes: the most likely one is scored for ADE, FDE and coverage; the K best decide minADE_K,
// minFDE_K and their miss rate, and the mixture the NLL.
TEST(TrajectoryScorer, ModesScoredAsArgoverseDefinesThem) {
  TrajectoryScorer scorer(2, 0.1, 2.0, {1, 2});
  Eigen::Matrix2Xd truth(2, 2);
  truth << 1, 2, 0, 0;
  const forecast::TrajectoryMode likely{0.7, {{1, 3, 1, 1, 0}, {2, 3, 1, 1, 0}}};      // 3 m off at both steps
  const forecast::TrajectoryMode unlikely{0.3, {{1, 0.5, 1, 1, 0}, {2, 1, 1, 1, 0}}};  // 0.5 m, then 1 m
  scorer.add({likely, unlikely}, truth);
  const report::MethodScore m = scorer.score("two", "learned");
  EXPECT_EQ(m.modes(), 2u);
  EXPECT_NEAR(m.ade_m(), 3.0, 1e-12);
  EXPECT_NEAR(m.fde_m(), 3.0, 1e-12);
  EXPECT_NEAR(m.miss_rate(), 1.0, 1e-12);
  EXPECT_NEAR(m.coverage_2sigma(), 0.0, 1e-12) << "3 sigma off";
  ASSERT_EQ(m.top_k_size(), 2);
  EXPECT_EQ(m.top_k(0).k(), 1u);
  EXPECT_NEAR(m.top_k(0).min_fde_m(), 3.0, 1e-12);
  EXPECT_NEAR(m.top_k(0).brier_min_fde_m(), 3.0 + 0.3 * 0.3, 1e-12);
  EXPECT_EQ(m.top_k(1).k(), 2u);
  EXPECT_NEAR(m.top_k(1).min_ade_m(), 0.75, 1e-12) << "the ADE of the mode of least FDE";
  EXPECT_NEAR(m.top_k(1).min_fde_m(), 1.0, 1e-12);
  EXPECT_NEAR(m.top_k(1).miss_rate(), 0.0, 1e-12);
  EXPECT_NEAR(m.top_k(1).brier_min_fde_m(), 1.0 + 0.7 * 0.7, 1e-12);
  const double step1 =
      -std::log(0.7 * std::exp(-gaussian_nll(likely.steps[0], 1, 0)) + 0.3 * std::exp(-gaussian_nll(unlikely.steps[0], 1, 0)));
  const double step2 =
      -std::log(0.7 * std::exp(-gaussian_nll(likely.steps[1], 2, 0)) + 0.3 * std::exp(-gaussian_nll(unlikely.steps[1], 2, 0)));
  EXPECT_NEAR(m.nll(), (step1 + step2) / 2, 1e-12) << "the mixture's NLL";
  EXPECT_TRUE(std::isfinite(mixture_nll({likely, unlikely}, 0, 1e6, 0))) << "log-sum-exp: finite however far the truth";
}

// INTERACTION's challenge miss, in the frame of the true final heading: lateral over 1 m, or
// longitudinal over 1 m below 1.4 m/s rising linearly to 2 m at 11 m/s.
TEST(ChallengeMiss, LateralAndLongitudinalBoundsInTheTruthsFinalHeading) {
  EXPECT_DOUBLE_EQ(ChallengeMiss::longitudinal_bound_m(0.0), 1.0);
  EXPECT_DOUBLE_EQ(ChallengeMiss::longitudinal_bound_m(1.4), 1.0);
  EXPECT_NEAR(ChallengeMiss::longitudinal_bound_m(6.2), 1.5, 1e-12);
  EXPECT_DOUBLE_EQ(ChallengeMiss::longitudinal_bound_m(11.0), 2.0);
  EXPECT_DOUBLE_EQ(ChallengeMiss::longitudinal_bound_m(30.0), 2.0);
  // Heading north-east at 11 m/s (1.1 m per 0.1 s step): 2 m along, 1 m across.
  Eigen::Matrix2Xd truth(2, 2);
  const double d = 1.1 / std::sqrt(2.0);
  truth << 0, d, 0, d;
  const ChallengeMiss fast(truth, 0.1);
  EXPECT_NEAR(fast.longitudinal_bound_m(), 2.0, 1e-12);
  const Eigen::Vector2d along(1 / std::sqrt(2.0), 1 / std::sqrt(2.0)), across(-1 / std::sqrt(2.0), 1 / std::sqrt(2.0));
  EXPECT_FALSE(fast.misses(1.9 * along));
  EXPECT_TRUE(fast.misses(2.1 * along));
  EXPECT_FALSE(fast.misses(-1.9 * along)) << "behind as ahead";
  EXPECT_FALSE(fast.misses(0.9 * across));
  EXPECT_TRUE(fast.misses(1.1 * across));
  EXPECT_TRUE(fast.misses(Eigen::Vector2d(1.5, 0.0))) << "1.06 m along and across: in the world frame's axes it would not";
  // Standing: both bounds 1 m, no heading: outside the 1 m circle.
  truth << 5, 5, 5, 5;
  const ChallengeMiss standing(truth, 0.1);
  // Where the recording has the final heading and speed, they count, not the last two positions:
  // recorded north at 11 m/s, the bounds are 2 m along y and 1 m across.
  const ChallengeMiss recorded(truth, 0.1, M_PI / 2, 11.0);
  EXPECT_NEAR(recorded.longitudinal_bound_m(), 2.0, 1e-12);
  EXPECT_FALSE(recorded.misses({0.9, 1.9})) << "0.9 m across and 1.9 m along the recorded heading";
  EXPECT_TRUE(standing.misses({0.9, 1.9})) << "standing by its positions: outside the 1 m circle";
  EXPECT_TRUE(recorded.misses({1.1, 0.0})) << "1.1 m across the recorded heading";
  EXPECT_FALSE(standing.misses({0.7, 0.7}));
  EXPECT_TRUE(standing.misses({0.8, 0.8}));
  EXPECT_THROW(ChallengeMiss(Eigen::Matrix2Xd(2, 1), 0.1), std::invalid_argument);
}

// A window misses the challenge only when each of its K modes does; pooling two scorers gives the
// scores of all their windows at once.
TEST(TrajectoryScorer, ChallengeMissOfEveryModeAndPooledByMerge) {
  Eigen::Matrix2Xd truth(2, 2);
  truth << 0, 1, 0, 0;  // east at 10 m/s: 1.9 m along, 1 m across
  const auto mode = [](double p, double x, double y) { return forecast::TrajectoryMode{p, {{0, 0, 1, 1, 0}, {x, y, 1, 1, 0}}}; };
  TrajectoryScorer one(2, 0.1, 2.0, {1, 2}), other(2, 0.1, 2.0, {1, 2}), both(2, 0.1, 2.0, {1, 2});
  const std::vector<forecast::TrajectoryMode> first_misses = {mode(0.6, 1.0, 1.5), mode(0.4, 2.5, 0.0)};  // lateral, then near
  const std::vector<forecast::TrajectoryMode> both_miss = {mode(0.6, 1.0, 1.5), mode(0.4, 3.5, 0.0)};
  one.add(first_misses, truth);
  other.add(both_miss, truth);
  both.add(first_misses, truth);
  both.add(both_miss, truth);
  const report::MethodScore single = one.score("m", "baseline");
  EXPECT_DOUBLE_EQ(single.top_k(0).challenge_miss_rate(), 1.0) << "the most likely mode is 1.5 m across";
  EXPECT_DOUBLE_EQ(single.top_k(1).challenge_miss_rate(), 0.0) << "the second is 1.5 m along, within 1.9 m";
  one.merge(other);
  const report::MethodScore merged = one.score("m", "baseline"), direct = both.score("m", "baseline");
  EXPECT_EQ(merged.windows(), 2u);
  EXPECT_DOUBLE_EQ(merged.top_k(1).challenge_miss_rate(), 0.5);
  EXPECT_EQ(merged.SerializeAsString(), direct.SerializeAsString()) << "merged as if scored at once";
  EXPECT_THROW(one.merge(TrajectoryScorer(3, 0.1, 2.0, {1, 2})), std::invalid_argument);
}

// The spread of errors whose RMSE grows as sqrt 2 (0.5 + 2 t): that line; floored where negative.
TEST(SpreadFit, TheLineThroughEachStepsMaximumLikelihoodSigma) {
  std::vector<double> rmse_m;
  for (int s = 1; s <= 30; ++s) rmse_m.push_back(std::sqrt(2.0) * (0.5 + 2.0 * 0.1 * s));
  const SpreadLine line = fit_spread_line(rmse_m, 0.1);
  EXPECT_NEAR(line.sigma0_m, 0.5, 1e-9);
  EXPECT_NEAR(line.growth_mps, 2.0, 1e-9);
  const SpreadLine exact = fit_spread_line(std::vector<double>(30, 0.0), 0.1);
  EXPECT_DOUBLE_EQ(exact.sigma0_m, 0.01) << "floored: a density stays finite";
  EXPECT_DOUBLE_EQ(exact.growth_mps, 0.0);
  EXPECT_THROW(fit_spread_line({}, 0.1), std::invalid_argument);
}

// Vehicles apart from pedestrians and cyclists, each place apart, ordered by kind then place.
TEST(WindowGroups, ByKindOfRoadUserAndByPlace) {
  auto scene_at = [](const std::string& place, std::uint64_t seed, core::AgentClass cls) {
    core::Scene s = moving_agent(30, 5, 0.0, seed);
    s.place = place;
    for (core::Frame& f : s.frames) f.agents.front().cls = cls;
    return s;
  };
  const std::vector<core::Scene> scenes = {scene_at("B", 1, core::AgentClass::kCar), scene_at("A", 2, core::AgentClass::kTruck),
                                           scene_at("A", 3, core::AgentClass::kPedestrian), scene_at("A", 4, core::AgentClass::kCar)};
  const data::WindowOptions options{10, 10, 5};
  const auto groups = window_groups(scenes, options);
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0].users, RoadUsers::kVehicles);
  EXPECT_EQ(groups[0].place, "A");
  EXPECT_EQ(groups[0].scenes, 2u) << "the truck's and the car's";
  EXPECT_EQ(groups[1].place, "B");
  EXPECT_EQ(groups[2].users, RoadUsers::kPedestriansAndCyclists);
  EXPECT_EQ(groups[2].windows.size(), data::make_windows(scenes[2], options).size());
  EXPECT_EQ(road_users_name(road_users_of(core::AgentClass::kCyclist)), "pedestrians and cyclists");
  EXPECT_EQ(road_users_of(core::AgentClass::kOther), RoadUsers::kOthers);
}

// A predictor that records what it was shown.
class Spy : public forecast::TrajectoryPredictor {
 public:
  std::string method() const override { return "spy"; }
  std::vector<std::optional<forecast::TrajectoryPrediction>> predict(const std::vector<const forecast::Track*>& tracks,
                                                                     const forecast::TrajectoryRequest& r,
                                                                     const forecast::NeighbourTracks&) override {
    std::vector<std::optional<forecast::TrajectoryPrediction>> out;
    for (const auto* t : tracks) {
      sizes.insert(t->size());
      latest_ns = std::max(latest_ns, t->back().stamp_ns);
      out.emplace_back(forecast::TrajectoryPrediction{
          {{1.0, std::vector<forecast::GaussianStep>(static_cast<std::size_t>(r.steps), {0, 0, 1, 1, 0})}}, "spy"});
    }
    return out;
  }
  std::set<std::size_t> sizes;
  std::int64_t latest_ns = 0;
};

TEST(Evaluation, NoFutureReachesThePredictorAndTheTruthStaysUntouched) {
  const auto windows = windows_of({moving_agent(40, 10, 0.0, 1)}, {10, 5, 3});
  ASSERT_FALSE(windows.empty());
  const auto copy = windows;
  Spy spy;
  score_predictor(spy, windows, kStep, 2.0);
  EXPECT_EQ(spy.sizes, std::set<std::size_t>{10}) << "exactly the observed steps";
  EXPECT_EQ(spy.latest_ns, (windows.back().first_index + 9) * kStep) << "nothing after the last observed frame";
  for (std::size_t k = 0; k < windows.size(); ++k) EXPECT_EQ(windows[k].future_m, copy[k].future_m);

  forecast::ConstantVelocityPredictor cv({1, 0.3, 0.5});
  const report::MethodScore exact = score_predictor(cv, windows, kStep, 2.0).score(cv.method(), "baseline");
  EXPECT_NEAR(exact.ade_m(), 0.0, 1e-9) << "constant velocity is exact on a constant-velocity track";
  EXPECT_EQ(exact.method(), "constant-velocity-k1");
}

TEST(ConstantVelocityFit, NoisyTracksChooseALongerAverage) {
  std::vector<core::Scene> scenes;
  for (std::uint64_t s = 1; s <= 5; ++s) scenes.push_back(moving_agent(200, 8, 0.3, s));
  const auto windows = windows_of(scenes, {20, 30, 2});
  const ConstantVelocityFit fit = fit_constant_velocity(windows, kStep, 10);
  ASSERT_EQ(fit.train_ade_m.size(), 10u);
  EXPECT_GT(fit.best.velocity_steps, 5) << "0.3 m noise per position: averaging wins";
  EXPECT_LT(fit.train_ade_m.back(), 0.5 * fit.train_ade_m.front());
  EXPECT_GT(fit.best.sigma_growth_mps, 0.0) << "errors grow with lead time";
  EXPECT_EQ(fit_constant_velocity(windows_of(scenes, {4, 3, 2}), kStep, 10).train_ade_m.size(), 3u) << "k capped at observed - 1";
  EXPECT_EQ(spread_sample(windows, 7).size(), 7u);
  EXPECT_EQ(spread_sample(windows, 7).front().first_index, windows.front().first_index);
}

TEST(EvalReport, MarkdownAndSvgCarryEveryMethod) {
  report::EvalReport r;
  r.set_dataset("d");
  r.set_step_s(0.5);
  r.set_predicted_steps(4);
  auto* split = r.add_splits();
  split->set_split("test");
  for (const char* name : {"constant-velocity-k1", "s1"}) {
    auto* m = split->add_methods();
    m->set_method(name);
    for (int k = 0; k < 4; ++k) m->add_rmse_m(0.5 * (k + 1));
  }
  const std::string md = format_eval_markdown(r);
  EXPECT_NE(md.find("| s1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("RMSE 1 s"), std::string::npos) << "columns at whole seconds";
  EXPECT_NE(md.find("RMSE 2 s"), std::string::npos);
  EXPECT_EQ(md.find("RMSE 1.5 s"), std::string::npos);
  const std::string svg = svg_line_plot("t <&>", "x", "y", {{"a", {1, 2}, {1, 2}}, {"b", {1, 2}, {2, NAN}}});
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("t &lt;&amp;&gt;"), std::string::npos) << "text escaped";
  std::size_t lines = 0;
  for (std::size_t p = svg.find("<polyline"); p != std::string::npos; p = svg.find("<polyline", p + 1)) ++lines;
  EXPECT_EQ(lines, 2u);
}

TEST(DatasetSelection, SyntheticSidesNeverShareAScene) {
  config::DatasetSelection s;
  s.mutable_synthetic()->set_agents(10);
  s.mutable_synthetic()->set_duration_s(2);
  s.mutable_synthetic()->set_warmup_s(1);
  const data::SelectedScenes scenes = data::select_scenes(s);
  EXPECT_EQ(scenes.train.size(), 4u);
  EXPECT_EQ(scenes.validation.size(), 1u);
  EXPECT_EQ(scenes.test.size(), 2u);
  std::set<std::string> names;
  for (const auto* side : {&scenes.train, &scenes.validation, &scenes.test}) {
    for (const auto& scene : *side) EXPECT_TRUE(names.insert(scene.name).second) << scene.name << " twice";
  }
  EXPECT_DOUBLE_EQ(scenes.step_s(), 0.1);
  s.add_path("/no/such/dataset");
  EXPECT_THROW(data::select_scenes(s), std::runtime_error);
}

// INTERACTION locations of that many recordings each, one car per recording, in a new folder.
std::filesystem::path write_places(const std::string& name, const std::map<std::string, int>& recordings) {
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / (name + "-" + std::to_string(::getpid()));
  for (const auto& [place, count] : recordings) {
    std::filesystem::create_directories(dir / place);
    for (int r = 0; r < count; ++r) {
      std::ofstream csv(dir / place / ("vehicle_tracks_0" + std::to_string(10 + r) + ".csv"));
      csv << "track_id,frame_id,timestamp_ms,agent_type,x,y,vx,vy,psi_rad,length,width\n";
      for (int f = 1; f <= 30; ++f) csv << "1," << f << "," << 100 * f << ",car," << f << ",0,10,0,0,4.5,1.8\n";
    }
  }
  return dir;
}

TEST(DatasetSelection, AHeldOutPlaceIsTheWholeTestSideAndNeverTrains) {
  const std::filesystem::path dir = write_places("held-out", {{"DR_A", 12}, {"DR_B", 12}});
  config::DatasetSelection s;
  s.add_path(dir.string());
  s.set_test_fraction(0.3);
  const data::SelectedScenes split = data::select_scenes(s);
  std::set<std::string> split_test;
  for (const auto& scene : split.test) split_test.insert(scene.recording);
  ASSERT_FALSE(split_test.empty());

  s.set_held_out_place("DR_B");
  const data::SelectedScenes held = data::select_scenes(s);
  EXPECT_EQ(held.test.size(), 12u) << "every recording of the place";
  for (const auto& scene : held.test) EXPECT_EQ(scene.place, "DR_B");
  for (const auto* side : {&held.train, &held.validation}) {
    for (const auto& scene : *side) {
      EXPECT_EQ(scene.place, "DR_A") << scene.recording;
      EXPECT_EQ(split_test.count(scene.recording), 0u) << scene.recording << " is on the split's test side";
    }
  }
  std::size_t a_trained = 0;
  for (const auto* side : {&split.train, &split.validation}) {
    a_trained += std::count_if(side->begin(), side->end(), [](const core::Scene& scene) { return scene.place == "DR_A"; });
  }
  EXPECT_EQ(held.train.size() + held.validation.size(), a_trained) << "the other place keeps its training and validation recordings";
  EXPECT_NE(held.split_rule.find("DR_B held out"), std::string::npos) << held.split_rule;

  s.set_held_out_place("DR_C");
  try {
    data::select_scenes(s);
    ADD_FAILURE() << "an unknown place was taken";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("DR_A, DR_B"), std::string::npos) << e.what();
  }
  s.clear_path();
  EXPECT_THROW(data::select_scenes(s), std::runtime_error) << "synthetic scenes have no place";
  std::filesystem::remove_all(dir);
}

TEST(DatasetSelection, AModelIsNeverScoredOnATestSideItMayHaveTrainedOn) {
  config::DatasetSelection trained;
  trained.add_path("../data/interaction");
  config::DatasetSelection scored = trained;
  EXPECT_FALSE(data::trained_on_test_side(trained, scored)) << "the same split";
  scored.set_test_per_place(true);
  const auto why = data::trained_on_test_side(trained, scored);
  ASSERT_TRUE(why);
  EXPECT_NE(why->find("by recording (seed 1), and this evaluation's is test fraction 0.2 of each place"), std::string::npos) << *why;
  scored = trained;
  scored.set_split_seed(2);
  EXPECT_TRUE(data::trained_on_test_side(trained, scored)) << "another seed";
  scored = trained;
  scored.set_test_fraction(0.3);
  EXPECT_TRUE(data::trained_on_test_side(trained, scored)) << "another fraction";
  // Held out: scored whole only by the model that left the place out.
  scored = trained;
  scored.set_held_out_place("DR_B");
  EXPECT_NE(data::trained_on_test_side(trained, scored).value_or("").find("trained on that place's training recordings"),
            std::string::npos);
  trained.set_held_out_place("DR_A");
  EXPECT_NE(data::trained_on_test_side(trained, scored).value_or("").find("left out DR_A, not that place"), std::string::npos);
  trained.set_held_out_place("DR_B");
  EXPECT_FALSE(data::trained_on_test_side(trained, scored));
  scored.clear_held_out_place();
  EXPECT_FALSE(data::trained_on_test_side(trained, scored)) << "a held-out model beside the split it was trained in";
  // Other data, and the synthetic generator, are not checked.
  scored.set_test_per_place(true);
  scored.set_path(0, "../data/argoverse");
  EXPECT_FALSE(data::trained_on_test_side(trained, scored));
  EXPECT_FALSE(data::trained_on_test_side(config::DatasetSelection(), config::DatasetSelection()));
}

TEST(DatasetSelection, TestPerPlaceScoresEveryPlaceAtItsShare) {
  // A place of 3 recordings beside one of 20: 20 % of each on the test side, at least one.
  const std::filesystem::path dir = write_places("per-place", {{"DR_A", 20}, {"DR_B", 3}});
  config::DatasetSelection s;
  s.add_path(dir.string());
  s.set_test_per_place(true);
  const data::SelectedScenes split = data::select_scenes(s);
  std::map<std::string, int> tested;
  for (const auto& scene : split.test) ++tested[scene.place];
  EXPECT_EQ(tested["DR_A"], 4);
  EXPECT_EQ(tested["DR_B"], 1);
  std::set<std::string> test_recordings;
  for (const auto& scene : split.test) test_recordings.insert(scene.recording);
  for (const auto* side : {&split.train, &split.validation}) {
    for (const auto& scene : *side) EXPECT_EQ(test_recordings.count(scene.recording), 0u) << scene.recording << " on both sides";
  }
  EXPECT_EQ(split.train.size() + split.validation.size() + split.test.size(), 23u) << "every recording on one side";
  EXPECT_NE(split.split_rule.find("of each place's recordings"), std::string::npos) << split.split_rule;
  // Held out with it: the other place's test recordings by place are still never trained on.
  s.set_held_out_place("DR_B");
  const data::SelectedScenes held = data::select_scenes(s);
  EXPECT_EQ(held.test.size(), 3u);
  for (const auto* side : {&held.train, &held.validation}) {
    for (const auto& scene : *side) EXPECT_EQ(test_recordings.count(scene.recording), 0u) << scene.recording;
  }
  EXPECT_EQ(held.train.size() + held.validation.size(), 16u);
  std::filesystem::remove_all(dir);
}

TEST(BehaviorEvaluation, RelativeSpeedThetaAndStylesPerWindow) {
  // A at 12 m/s two metres beside B at 10 m/s (neighbours within 10 m), 40 frames.
  core::Scene scene;
  scene.name = "pair";
  scene.step_ns = kStep;
  for (int k = 0; k < 40; ++k) {
    core::Frame f;
    f.index = k;
    f.stamp_ns = k * kStep;
    core::Agent a, b;
    a.id = 1;
    a.x_m = 1.2 * k;
    b.id = 2;
    b.x_m = 1.0 * k;
    b.y_m = 2.0;
    f.agents = {a, b};
    scene.frames.push_back(f);
  }
  data::SelectedScenes selected;
  selected.styles["pair"] = {{1, data::DriverStyle::kAggressive}, {2, data::DriverStyle::kNormal}};
  const auto windows = windows_of({scene}, {10, 10, 5});
  config::InspectConfig c;
  c.mutable_degree()->set_window_s(0.5);
  const auto b = behavior_windows({scene}, windows, selected, c);
  ASSERT_EQ(b.size(), windows.size());
  for (std::size_t k = 0; k < b.size(); ++k) {
    ASSERT_TRUE(b[k].relative_speed);
    EXPECT_NEAR(*b[k].relative_speed, windows[k].agent == 1 ? 0.2 : 1.0 / 1.2 - 1.0, 1e-9);
    ASSERT_TRUE(b[k].style);
    EXPECT_TRUE(b[k].theta_rate_observed) << "seen for longer than the 0.5 s window";
  }
  // Calibrated on these very windows, the speed baseline separates the two styles perfectly; the
  // rule cannot (neither meets new neighbours), and both are scored on the same windows.
  const report::BehaviorReport r = evaluate_behavior(b, b);
  ASSERT_EQ(r.methods_size(), 2);
  EXPECT_EQ(r.methods(0).windows(), r.methods(1).windows());
  EXPECT_EQ(r.methods(0).windows(), b.size());
  EXPECT_DOUBLE_EQ(r.methods(1).weighted_accuracy(), 1.0);
  EXPECT_LT(r.methods(0).weighted_accuracy(), 1.0);
  std::uint64_t sum = 0;
  for (auto v : r.methods(1).confusion()) sum += v;
  EXPECT_EQ(sum, r.methods(1).windows());
  EXPECT_NE(r.truth().find("styles"), std::string::npos);

  // A classifier of one unit on speed_vs_neighbours (faster: overspeeding, slower: neutral) is
  // scored on the same windows, from the features of each window's observed frames.
  for (const BehaviorWindow& w : b) {
    ASSERT_TRUE(w.features);
    EXPECT_NEAR((*w.features)(0), *w.relative_speed, 1e-9) << "the same speeds, the same neighbours";
  }
  const auto n = static_cast<Eigen::Index>(behavior::kBehaviorFeatureCount);
  inference::BehaviorClassifierModel classifier(1, 10, 0.1, {Eigen::VectorXd::Zero(n), Eigen::VectorXd::Ones(n)}, 1);
  for (nn::Parameter* p : classifier.parameters()) p->value.setZero();
  classifier.parameters()[0]->value(0, 0) = 10.0;              // hidden = tanh(10 speed_vs_neighbours)
  classifier.parameters()[2]->value.col(0) << 5.0, -5.0, 0.0;  // over, neutral, under
  classifier.parameters()[3]->value.col(0) << 0.0, 0.0, -100.0;
  const report::BehaviorReport learned = evaluate_behavior(b, b, &classifier, "one-unit");
  ASSERT_EQ(learned.methods_size(), 3);
  EXPECT_EQ(learned.methods(2).method(), "learned: one-unit");
  EXPECT_EQ(learned.methods(2).windows(), learned.methods(0).windows());
  EXPECT_DOUBLE_EQ(learned.methods(2).weighted_accuracy(), 1.0);
  std::vector<BehaviorWindow> without = b;
  without[0].features.reset();
  const report::BehaviorScore partly = evaluate_behavior(b, without, &classifier, "one-unit").methods(2);
  EXPECT_EQ(partly.confusion(3) + partly.confusion(7) + partly.confusion(11), 1u) << "no features: UNKNOWN";
}

}  // namespace
}  // namespace roadcast::eval

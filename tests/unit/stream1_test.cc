#include <cmath>
#include <filesystem>
#include <random>

#include <gtest/gtest.h>

#include "data/synthetic_scene.h"
#include "data/trajectory_window.h"
#include "forecast/constant_velocity_predictor.h"
#include "gradient_check.h"
#include "learned/cluster_targets.h"
#include "learned/fallback_predictor.h"
#include "learned/stream1_inference.h"
#include "learned/stream1_predictor.h"
#include "learned/stream1_task.h"
#include "learned/trainer.h"
#include "learned/trajectory_predictor_factory.h"
#include "nn/gaussian_head.h"
#include "nn/model_file.h"

namespace roadcast::learned {
namespace {

// A straight track at `speed` m/s heading `heading` rad from `start`, one position per step.
Eigen::Matrix2Xd straight(int n, double speed, double heading, Eigen::Vector2d start = {0, 0}, double step_s = 0.1) {
  Eigen::Matrix2Xd m(2, n);
  for (int t = 0; t < n; ++t) m.col(t) = start + speed * step_s * t * Eigen::Vector2d(std::cos(heading), std::sin(heading));
  return m;
}

std::deque<forecast::TrackSample> as_track(const Eigen::Matrix2Xd& m, std::int64_t step_ns = 100'000'000) {
  std::deque<forecast::TrackSample> t;
  for (Eigen::Index k = 0; k < m.cols(); ++k) t.push_back({k * step_ns, m(0, k), m(1, k)});
  return t;
}

std::vector<data::TrajectoryWindow> synthetic_windows(std::uint64_t seed, int observed, int predicted) {
  config::SyntheticConfig c;
  c.set_agents(30);
  c.set_duration_s(8);
  c.set_warmup_s(10);
  c.set_seed(seed);
  return data::make_windows(data::generate_synthetic_scene(c).scene, {observed, predicted, 5});
}

TEST(Stream1Features, AgentCentricPositionsAndDisplacements) {
  const Stream1Geometry g{5, 3, 0.1, 2, 2, true};
  const Stream1Observation o = observe(straight(5, 10.0, 0.7, {100, -50}), g);
  ASSERT_EQ(o.inputs.rows(), kStream1InputSize);
  ASSERT_EQ(o.inputs.cols(), 4);
  for (int t = 0; t < 4; ++t) {
    EXPECT_NEAR(o.inputs(0, t), -1.0 * (3 - t), 1e-9) << "x: metres behind the last position";
    EXPECT_NEAR(o.inputs(1, t), 0.0, 1e-9) << "y: on the heading";
    EXPECT_NEAR(o.inputs(2, t), 1.0, 1e-9) << "dx per step";
    EXPECT_NEAR(o.inputs(3, t), 0.0, 1e-9);
  }
  EXPECT_NEAR(o.velocity_mps.x(), 10.0, 1e-9);
  EXPECT_NEAR(reference_m(o, g, 2).x(), 3.0, 1e-9) << "constant velocity 0.3 s ahead";
  EXPECT_EQ(reference_m(o, Stream1Geometry{5, 3, 0.1, 2, 2, false}, 2), Eigen::Vector2d::Zero());
  EXPECT_THROW(observe(straight(4, 1, 0), g), std::invalid_argument);
}

TEST(Stream1Model, GradientCheckThroughNormalizationScaleAndReference) {
  const Stream1Geometry g{4, 3, 0.1, 2, 2, true};
  std::vector<Stream1Sample> samples;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n;
  for (int k = 0; k < 3; ++k) {
    Eigen::Matrix2Xd obs = straight(4, 5.0 + k, 0.3 * k);
    for (Eigen::Index i = 0; i < obs.size(); ++i) obs.data()[i] += 0.05 * n(rng);
    Stream1Sample s{observe(obs, g), 3.0 * Eigen::Matrix2Xd::Random(2, 3)};
    samples.push_back(s);
  }
  Stream1Model model(g, 3, 7);
  model.fit_normalization(samples);
  std::vector<const Stream1Observation*> batch;
  for (const auto& s : samples) batch.push_back(&s.observation);
  const auto loss = [&](std::vector<Eigen::MatrixXd>* d) {
    const auto out = model.forward(batch);
    double total = 0;
    for (int s = 0; s < 3; ++s) {
      Eigen::MatrixXd target(2, 3), ds;
      for (int j = 0; j < 3; ++j) target.col(j) = samples[static_cast<std::size_t>(j)].target_m.col(s);
      total += nn::gaussian_nll(out[static_cast<std::size_t>(s)], target, ds);
      if (d) d->push_back(ds);
    }
    return total;
  };
  std::vector<Eigen::MatrixXd> d;
  loss(&d);
  model.backward(d);
  for (nn::Parameter* p : model.parameters()) {
    const Eigen::MatrixXd analytic = p->grad;
    // The output scale (about 3 m here) enters every gradient: a missed factor is an O(1) error,
    // central-difference noise on near-zero recurrent gradients stays under 1e-3.
    EXPECT_LT(nn::worst_relative_error(p->value, analytic, [&] { return loss(nullptr); }), 1e-3) << p->name;
  }
}

TEST(Stream1Model, FileRoundTripForecastsIdenticallyAndRefusesMisfits) {
  const Stream1Geometry g{6, 4, 0.1, 3, 2, true};
  const auto windows = synthetic_windows(1, 6, 4);
  const auto samples = make_stream1_samples(windows, g);
  Stream1Model model(g, 5, 2);
  model.fit_normalization(samples);
  model::ModelFile file = model.to_file();
  file.set_model_id("round-trip");
  const std::string path = ::testing::TempDir() + "/stream1_round_trip.rcmodel";
  nn::write_model_file(path, file);
  Stream1Model loaded = Stream1Model::from_file(nn::read_model_file(path));
  std::vector<const Stream1Observation*> batch = {&samples[0].observation, &samples[1].observation};
  const auto a = model.forward(batch), b = loaded.forward(batch);
  for (std::size_t s = 0; s < a.size(); ++s) EXPECT_EQ(a[s], b[s]) << "step " << s;

  model::ModelFile other = file;
  other.mutable_architecture()->set_kind("stream2-lstm-encoder-decoder");
  EXPECT_THROW(Stream1Model::from_file(other), std::runtime_error);
  model::ModelFile bare = file;
  bare.mutable_normalization()->clear_input_std();
  EXPECT_THROW(Stream1Model::from_file(bare), std::runtime_error);
  model::ModelFile wider = file;
  wider.mutable_architecture()->set_hidden_size(6);
  try {
    Stream1Model::from_file(wider);
    FAIL() << "a 6-wide architecture over 5-wide weights must not load";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("encoder.W"), std::string::npos) << e.what();
  }
}

TEST(Stream1Inference, GivesWhatTheModelsForwardGivesToFloatPrecision) {
  const Stream1Geometry g{6, 4, 0.1, 3, 2, true};
  const auto samples = make_stream1_samples(synthetic_windows(1, 6, 4), g);
  ASSERT_GE(samples.size(), 8u);
  Stream1Model model(g, 5, 2);
  model.fit_normalization(samples);
  Stream1Inference inference(model);
  for (const std::size_t n : {std::size_t{8}, std::size_t{3}}) {
    std::vector<const Stream1Observation*> batch;
    for (std::size_t j = 0; j < n; ++j) batch.push_back(&samples[j].observation);
    const auto expected = model.forward(batch);
    const Eigen::MatrixXd got = inference.run(batch).cast<double>();
    ASSERT_EQ(got.cols(), 4 * static_cast<Eigen::Index>(n));
    for (int s = 0; s < 4; ++s) {
      const Eigen::MatrixXd diff = got.middleCols(s * static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n)) - expected[static_cast<std::size_t>(s)];
      EXPECT_LT(diff.cwiseAbs().maxCoeff(), 1e-4) << n << " agents, step " << s;
    }
  }
}

TEST(Stream1Predictor, ForecastsRotateAndMoveWithTheWorld) {
  const Stream1Geometry g{6, 4, 0.1, 3, 2, true};
  Stream1Model model(g, 5, 2);
  const auto samples = make_stream1_samples(synthetic_windows(1, 6, 4), g);
  model.fit_normalization(samples);
  Stream1Predictor predictor(std::move(model), "m");
  Eigen::Matrix2Xd track = straight(8, 12.0, 0.0);
  track(1, 7) += 0.3;  // a swerve, so the forecast is not symmetric
  const double turn = 1.1;
  Eigen::Matrix2d r;
  r << std::cos(turn), -std::sin(turn), std::sin(turn), std::cos(turn);
  const Eigen::Vector2d shift(250, -40);
  const Eigen::Matrix2Xd moved = (r * track).colwise() + shift;
  const auto t1 = as_track(track), t2 = as_track(moved);
  const std::deque<forecast::TrackSample> short_track = as_track(straight(3, 1, 0));
  const auto f = predictor.predict({&t1, &t2, &short_track}, {100'000'000, 3});
  ASSERT_TRUE(f[0] && f[1]);
  EXPECT_FALSE(f[2]) << "3 samples are too few for 6 observed steps";
  ASSERT_EQ(f[0]->steps.size(), 3u) << "the request's horizon, under the model's";
  EXPECT_EQ(f[0]->method, "m");
  for (int s = 0; s < 3; ++s) {
    const auto& a = f[0]->steps[s];
    const auto& b = f[1]->steps[s];
    const Eigen::Vector2d expected = r * Eigen::Vector2d(a.mean_x_m, a.mean_y_m) + shift;
    // The network runs in float: to its precision.
    EXPECT_NEAR(b.mean_x_m, expected.x(), 1e-5);
    EXPECT_NEAR(b.mean_y_m, expected.y(), 1e-5);
    // Covariance rotates: its trace and determinant stay.
    const double ta = a.sigma_x_m * a.sigma_x_m + a.sigma_y_m * a.sigma_y_m, tb = b.sigma_x_m * b.sigma_x_m + b.sigma_y_m * b.sigma_y_m;
    EXPECT_NEAR(ta, tb, 1e-5 * ta);
    const double da = a.sigma_x_m * a.sigma_x_m * a.sigma_y_m * a.sigma_y_m * (1 - a.rho * a.rho);
    const double db = b.sigma_x_m * b.sigma_x_m * b.sigma_y_m * b.sigma_y_m * (1 - b.rho * b.rho);
    EXPECT_NEAR(da, db, 1e-4 * da);
  }
}

config::TrainingSchedule small_schedule(int steps) {
  config::TrainingSchedule c;
  c.set_steps(steps);
  c.set_warm_up_steps(20);
  c.set_batch_size(16);
  c.set_time_budget_s(0);
  c.set_checkpoint_every_steps(30);
  c.set_validate_every_steps(30);
  return c;
}

TEST(Trainer, Stream1LearnsAndResumesExactlyFromACheckpoint) {
  const Stream1Geometry g{8, 6, 0.1, 3, 2, true};
  const auto train = make_stream1_samples(synthetic_windows(1, 8, 6), g);
  const auto validation = make_stream1_samples(synthetic_windows(2, 8, 6), g);
  auto make_task = [&] {
    Stream1Model m(g, 8, 4);
    m.fit_normalization(train);
    return Stream1Task(std::move(m), train, validation);
  };
  Stream1Task whole_task = make_task();
  const double before = whole_task.validation_loss();
  Trainer whole(small_schedule(90), whole_task);
  std::vector<model::ModelFile> checkpoints;
  const TrainingResult r = whole.train(nullptr, [&](const model::ModelFile& f) { checkpoints.push_back(f); });
  EXPECT_EQ(r.steps_done, 90);
  EXPECT_LT(r.best_validation_loss, before - 1.0) << "validation NLL from " << before;
  ASSERT_GE(checkpoints.size(), 3u);
  const model::ModelFile& final_state = checkpoints.back();

  // Stop at step 30 (the first checkpoint), resume, and end exactly where the whole run ended.
  Stream1Task resumed_task = make_task();
  Trainer resumed(small_schedule(90), resumed_task);
  resumed.resume(checkpoints.front());
  std::vector<model::ModelFile> later;
  resumed.train(nullptr, [&](const model::ModelFile& f) { later.push_back(f); });
  ASSERT_FALSE(later.empty());
  EXPECT_EQ(nn::weights_checksum(later.back()), nn::weights_checksum(final_state)) << "the same weights, bit for bit";
  model::ModelFile not_a_checkpoint = r.best;
  not_a_checkpoint.clear_training_state();
  Stream1Task other = make_task();
  EXPECT_THROW(Trainer(small_schedule(90), other).resume(not_a_checkpoint), std::runtime_error);
}

// Four cars in a chain 6 m apart (one component, whose Fiedler vector splits it in two pairs) and
// a fifth far away (alone), all driving along x at 10 m/s.
core::Scene chain_scene() {
  core::Scene scene;
  scene.name = "chain";
  scene.step_ns = 100'000'000;
  for (int k = 0; k < 12; ++k) {
    core::Frame f;
    f.index = k;
    f.stamp_ns = k * scene.step_ns;
    for (int a = 0; a < 5; ++a) {
      core::Agent agent;
      agent.id = static_cast<core::AgentId>(a + 1);
      agent.x_m = (a < 4 ? 6.0 * a : 500.0) + 1.0 * k;
      agent.y_m = a == 1 ? 1.0 : 0.0;
      f.agents.push_back(agent);
    }
    scene.frames.push_back(f);
  }
  return scene;
}

TEST(ClusterTargets, SpectralBisectionOfTheLastObservedGraph) {
  const core::Scene scene = chain_scene();
  const auto windows = data::make_windows(scene, {6, 4, 100});
  ASSERT_EQ(windows.size(), 5u);
  const Stream1Geometry g{6, 4, 0.1, 3, 2, true};
  auto samples = make_stream1_samples(windows, g);
  const auto stats = attach_cluster_targets(samples, windows, {scene}, config::GraphConfig(), config::SpectrumConfig(),
                                            persistence_fiedler_forecast());
  EXPECT_EQ(stats.steps_with_target, 4u * 4u) << "the chain's four cars at each of 4 steps";
  EXPECT_DOUBLE_EQ(stats.mean_cluster_size, 2.0);
  for (std::size_t k = 0; k < windows.size(); ++k) {
    if (windows[k].agent == 5) {
      EXPECT_TRUE(samples[k].cluster_valid.empty()) << "a lone agent has no cluster";
      continue;
    }
    ASSERT_EQ(samples[k].cluster_valid.size(), 4u);
    // Agents 1, 2 pair up, and 3, 4: the centre at the last step is their mean, in this agent's frame.
    const bool first_pair = windows[k].agent <= 2;
    const Eigen::Vector2d truth_mean = first_pair ? Eigen::Vector2d(3.0 + 9, 0.5) : Eigen::Vector2d(15.0 + 9, 0.0);
    EXPECT_LT((samples[k].cluster_centre_m.col(3) - samples[k].observation.frame.to_agent(truth_mean)).norm(), 1e-9)
        << "agent " << windows[k].agent;
    EXPECT_NEAR(samples[k].cluster_spread_m(0, 3), 3.0, 1e-9) << "half the 6 m gap";
    EXPECT_NEAR(samples[k].cluster_spread_m(1, 3), first_pair ? 0.5 : 0.0, 1e-9);
  }
}

TEST(Stream1Task, RegularizedLossGradientChecks) {
  const core::Scene scene = chain_scene();
  const auto windows = data::make_windows(scene, {6, 4, 100});
  const Stream1Geometry g{6, 4, 0.1, 3, 2, true};
  auto samples = make_stream1_samples(windows, g);
  attach_cluster_targets(samples, windows, {scene}, config::GraphConfig(), config::SpectrumConfig(), persistence_fiedler_forecast());
  config::SpectralRegularizationConfig r;
  r.set_enabled(true);
  r.set_b1(0.7);
  r.set_b2(1.3);
  Stream1Model m(g, 3, 9);
  m.fit_normalization(samples);
  Stream1Task plain(Stream1Model::from_file(m.to_file()), samples, {});
  Stream1Task task(std::move(m), samples, {}, r);
  std::vector<const Stream1Sample*> batch;
  for (const auto& s : samples) batch.push_back(&s);
  EXPECT_GT(task.loss(batch, false, true, false), plain.loss(batch, false, true, false) + 0.1) << "the term adds to the loss";
  EXPECT_EQ(task.loss(batch, false, false, false), plain.loss(batch, false, false, false)) << "and only the term";
  task.loss(batch, false, true, true);
  for (nn::Parameter* p : task.model().parameters()) {
    const Eigen::MatrixXd analytic = p->grad;
    EXPECT_LT(nn::worst_relative_error(p->value, analytic, [&] { return task.loss(batch, false, true, false); }), 1e-3) << p->name;
  }
}

TEST(FallbackPredictor, ShortTracksGetTheBaseline) {
  const Stream1Geometry g{6, 4, 0.1, 3, 2, true};
  Stream1Model model(g, 4, 2);
  model.fit_normalization(make_stream1_samples(synthetic_windows(1, 6, 4), g));
  FallbackPredictor p(std::make_unique<Stream1Predictor>(std::move(model), "m"),
                      std::make_unique<forecast::ConstantVelocityPredictor>(forecast::ConstantVelocityParameters{}));
  const auto long_track = as_track(straight(8, 10, 0)), short_track = as_track(straight(2, 10, 0));
  const auto f = p.predict({&short_track, &long_track}, {100'000'000, 4});
  ASSERT_TRUE(f[0] && f[1]);
  EXPECT_NEAR(f[0]->steps[3].mean_x_m, 1.0 + 4.0, 1e-9) << "constant velocity for the short track";
  EXPECT_EQ(f[0]->method, "constant-velocity-k1") << "and it says so";
  EXPECT_EQ(f[1]->method, "m");
  EXPECT_EQ(p.method(), "m (constant-velocity-k1 for short tracks)");
}

TEST(TrajectoryPredictorFactory, ShippedModelFitsTheDefaultConfigAndMisfitsAreRefused) {
  config::TrajectoryServiceConfig c;
  ASSERT_TRUE(std::filesystem::exists(default_stream1_model_path())) << default_stream1_model_path();
  auto p = make_trajectory_predictor(c);
  EXPECT_NE(p->method().find("stream1"), std::string::npos) << p->method();
  const auto track = as_track(straight(25, 20, 0.5));
  const auto f = p->predict({&track}, {100'000'000, c.horizon_steps()});
  ASSERT_TRUE(f[0]);
  EXPECT_EQ(f[0]->steps.size(), static_cast<std::size_t>(c.horizon_steps()));
  EXPECT_NEAR(f[0]->steps[29].mean_x_m, track.back().x_m + 60 * std::cos(0.5), 10.0) << "20 m/s for 3 s, give or take";

  c.set_step_s(0.05);
  EXPECT_THROW(make_trajectory_predictor(c), std::runtime_error) << "the model's step is 0.1 s";
  c.set_step_s(0.1);
  c.set_horizon_steps(100);
  EXPECT_THROW(make_trajectory_predictor(c), std::runtime_error) << "beyond the model's horizon";
  c.set_horizon_steps(30);
  c.set_model_path("no-such-model.rcmodel");
  EXPECT_THROW(make_trajectory_predictor(c), std::runtime_error);
  c.set_predictor(config::TrajectoryServiceConfig::CONSTANT_VELOCITY);
  EXPECT_EQ(make_trajectory_predictor(c)->method(), "constant-velocity-k1");
}

}  // namespace
}  // namespace roadcast::learned

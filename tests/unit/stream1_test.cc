#include <cmath>
#include <filesystem>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "data/synthetic_scene.h"
#include "data/trajectory_window.h"
#include "eval/trajectory_evaluation.h"
#include "forecast/constant_velocity_predictor.h"
#include "gradient_check.h"
#include "inference/fallback_predictor.h"
#include "inference/stream1_inference.h"
#include "inference/stream1_predictor.h"
#include "inference/trajectory_predictor_factory.h"
#include "nn/gaussian_head.h"
#include "nn/model_file.h"
#include "nn/optimizer.h"
#include "nn/softmax.h"
#include "train/cluster_targets.h"
#include "train/sigma_calibration.h"
#include "train/stream1_sample_export.h"
#include "train/stream1_task.h"
#include "train/trainer.h"

namespace roadcast::inference {
namespace {

// A straight track at `speed` m/s heading `heading` rad from `start`, one position per step.
Eigen::Matrix2Xd straight(int n, double speed, double heading, Eigen::Vector2d start = {0, 0}, double step_s = 0.1) {
  Eigen::Matrix2Xd m(2, n);
  for (int t = 0; t < n; ++t) m.col(t) = start + speed * step_s * t * Eigen::Vector2d(std::cos(heading), std::sin(heading));
  return m;
}

forecast::Track as_track(const Eigen::Matrix2Xd& m, std::int64_t step_ns = 100'000'000) {
  forecast::Track t;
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

// A small network of `modes` modes: the direct decoder unless told.
Stream1Network net(int hidden, int modes = 3, nn::DecoderKind decoder = nn::DecoderKind::kDirect) { return {hidden, modes, decoder}; }

TEST(Stream1Features, AgentCentricPositionsAndDisplacements) {
  const Stream1Geometry g{5, 3, 0.1, 2, 2, true};
  const Stream1Observation o = observe(straight(5, 10.0, 0.7, {100, -50}), g);
  ASSERT_EQ(o.inputs.rows(), kStream1StepFeatures);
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

// Read two steps at a time, the encoder's inputs are the same features side by side, the oldest
// that do not fill an input left out; mirroring flips every y of them.
TEST(Stream1Features, StepsPerInputStacksConsecutiveStepsOldestLeftOut) {
  Eigen::Matrix2Xd track = straight(6, 10.0, 0.3, {5, 7});
  track(1, 3) += 0.4;
  const Stream1Geometry one{6, 3, 0.1, 2, 2, true};
  Stream1Geometry two = one;
  two.steps_per_input = 2;
  const Stream1Observation a = observe(track, one), b = observe(track, two);
  ASSERT_EQ(encoder_steps(two), 2) << "5 steps of features, 2 a time: 2 inputs, the oldest step left out";
  ASSERT_EQ(b.inputs.rows(), 8);
  ASSERT_EQ(b.inputs.cols(), 2);
  for (int e = 0; e < 2; ++e) {
    EXPECT_EQ(b.inputs.col(e).head(4), a.inputs.col(1 + 2 * e)) << "input " << e << ": the older step on top";
    EXPECT_EQ(b.inputs.col(e).tail(4), a.inputs.col(2 + 2 * e));
  }
  EXPECT_EQ(b.velocity_mps, a.velocity_mps);
  const train::Stream1Sample m = train::mirrored(train::Stream1Sample{b, Eigen::Matrix2Xd::Zero(2, 3)}, two);
  for (const int r : {1, 3, 5, 7}) EXPECT_EQ(m.observation.inputs.row(r), -b.inputs.row(r)) << "row " << r << " is a y";
  for (const int r : {0, 2, 4, 6}) EXPECT_EQ(m.observation.inputs.row(r), b.inputs.row(r));
  Stream1Geometry too_many = one;
  too_many.steps_per_input = 6;
  EXPECT_THROW(observe(track, too_many), std::invalid_argument) << "more steps per input than there are";
  EXPECT_THROW(Stream1Model(too_many, net(4), 1), std::invalid_argument);
}

// Graph context: per slot (nearest neighbour first, within the radius at the last step), at each
// input's last step the neighbour's offset and relative displacement in the agent frame and a 1;
// zeros for an empty slot and where the neighbour was unseen; mirroring flips their y too.
TEST(Stream1Features, NeighbourSlotsHoldRelativePositionAndMotionNearestFirst) {
  Stream1Geometry g{7, 3, 0.1, 2, 2, true};
  g.steps_per_input = 2;
  g.neighbours = 3;
  g.neighbour_radius_m = 10.0;
  // Heading along world y (agent x = world y, agent y = -world x), 1 m a step.
  const Eigen::Matrix2Xd track = straight(7, 10.0, M_PI / 2);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  Eigen::MatrixXd around(6, 7);
  around.topRows(2) = track.colwise() + Eigen::Vector2d(-3.0, 4.0);     // 4 m ahead, 3 m left, same speed
  around.middleRows(2, 2) = straight(7, 20.0, M_PI / 2, {2.0, 0.0});    // 2 m right, faster: 2 m a step
  around.middleRows(2, 2).col(2).setConstant(nan);                      // unseen at step 2
  around.bottomRows(2) = track.colwise() + Eigen::Vector2d(0.0, 30.0);  // out of the radius
  const Stream1Observation o = observe(track, g, around);
  ASSERT_EQ(stream1_input_size(g), 8 + 15);
  ASSERT_EQ(o.inputs.rows(), 23);
  ASSERT_EQ(o.inputs.cols(), 3);
  // The neighbour 5 m away fills the first slot, the one 6.3 m away the second.
  for (int i = 0; i < 3; ++i) {
    const int t = 2 + 2 * i;  // the input's last step
    const auto first = o.inputs.col(i).segment<5>(8), second = o.inputs.col(i).segment<5>(13), third = o.inputs.col(i).segment<5>(18);
    EXPECT_NEAR(first(0), 4.0, 1e-9) << "input " << i;
    EXPECT_NEAR(first(1), 3.0, 1e-9) << "world -x is the agent's left";
    EXPECT_NEAR(first(2), 0.0, 1e-9);
    EXPECT_NEAR(first(3), 0.0, 1e-9);
    EXPECT_EQ(first(4), 1.0);
    if (t == 2) {
      EXPECT_EQ(second, Eigen::VectorXd::Zero(5)) << "unseen at step 2: nothing from it until its run, which starts after";
    } else {
      EXPECT_NEAR(second(0), 1.0 * t, 1e-9) << "it gains 1 m a step";
      EXPECT_NEAR(second(1), -2.0, 1e-9);
      EXPECT_NEAR(second(2), 1.0, 1e-9);
      EXPECT_EQ(second(4), 1.0);
    }
    EXPECT_EQ(third, Eigen::VectorXd::Zero(5)) << "30 m off: the slot stays empty";
  }
  const train::Stream1Sample m = train::mirrored(train::Stream1Sample{o, Eigen::Matrix2Xd::Zero(2, 3)}, g);
  for (int r = 0; r < 23; ++r) {
    const bool lateral = r < 8 ? (r % 4 == 1 || r % 4 == 3) : ((r - 8) % 5 == 1 || (r - 8) % 5 == 3);
    EXPECT_EQ(lateral_input(g, r), lateral) << "row " << r;
    EXPECT_EQ(m.observation.inputs.row(r), (lateral ? -1.0 : 1.0) * o.inputs.row(r)) << "row " << r;
  }
  EXPECT_EQ(observe(track, g).inputs.bottomRows(15), Eigen::MatrixXd::Zero(15, 3)) << "no neighbours given: every slot empty";
  EXPECT_THROW(observe(track, g, around.leftCols(6)), std::invalid_argument) << "neighbours over other steps";
  g.neighbour_radius_m = 0.0;
  EXPECT_THROW(observe(track, g, around), std::invalid_argument) << "slots need a radius";
}

// The whole training loss, winner takes all (each sample's closest mode gets the NLL or, in the
// warm-up, the squared error; the logits the cross-entropy) through the output scale, the
// reference and the normalization, for both decoders.
class Stream1Decoders : public ::testing::TestWithParam<nn::DecoderKind> {};

TEST_P(Stream1Decoders, WinnerTakesAllLossGradientChecks) {
  const Stream1Geometry g{4, 3, 0.1, 2, 2, true};
  std::vector<train::Stream1Sample> samples;
  std::mt19937_64 rng(3);
  std::normal_distribution<double> n;
  for (int k = 0; k < 5; ++k) {
    Eigen::Matrix2Xd obs = straight(4, 5.0 + k, 0.3 * k);
    for (Eigen::Index i = 0; i < obs.size(); ++i) obs.data()[i] += 0.05 * n(rng);
    train::Stream1Sample s{observe(obs, g), 3.0 * Eigen::Matrix2Xd::Random(2, 3)};
    samples.push_back(s);
  }
  Stream1Model model(g, net(3, 3, GetParam()), 7);
  model.set_normalization(train::fit_normalization(samples, model.geometry()));
  train::ModeTraining anchored;
  anchored.mode_loss_weight = 0.7;
  anchored.anchored = GetParam() == nn::DecoderKind::kDirect;
  train::Stream1Task task(std::move(model), samples, {}, {}, anchored);
  std::vector<const train::Stream1Sample*> batch;
  for (const auto& s : samples) batch.push_back(&s);
  for (const bool warm_up : {true, false}) {
    for (nn::Parameter* p : task.parameters()) p->zero_grad();
    task.loss(batch, warm_up, false, true);
    for (nn::Parameter* p : task.parameters()) {
      const Eigen::MatrixXd analytic = p->grad;
      // The output scale (about 3 m here) enters every gradient: a missed factor is an O(1) error,
      // central-difference noise on near-zero recurrent gradients stays under 1e-3.
      EXPECT_LT(nn::worst_relative_error(p->value, analytic, [&] { return task.loss(batch, warm_up, false, false); }), 1e-3)
          << p->name << (warm_up ? " (warm-up)" : "");
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Decoders, Stream1Decoders, ::testing::Values(nn::DecoderKind::kRecurrent, nn::DecoderKind::kDirect),
                         [](const auto& info) { return info.param == nn::DecoderKind::kDirect ? "Direct" : "Recurrent"; });

// Cars that come straight at 10 m/s and then turn left or right, half each, with nothing in the
// observed window to tell which: one mode can only split the difference, two modes learn a turn
// each, at about even odds.
TEST(Stream1Task, TwoModesLearnAFork) {
  const Stream1Geometry g{5, 10, 0.1, 2, 1, true};
  std::vector<train::Stream1Sample> samples;
  for (int k = 0; k < 64; ++k) {
    const double side = k % 2 ? 1.0 : -1.0;
    train::Stream1Sample s{observe(straight(5, 10.0, 0.0), g), Eigen::Matrix2Xd(2, 10)};
    for (int t = 0; t < 10; ++t) s.target_m.col(t) = Eigen::Vector2d(1.0 * (t + 1), side * 0.04 * (t + 1) * (t + 1));
    samples.push_back(s);
  }
  std::vector<const train::Stream1Sample*> batch;
  for (const auto& s : samples) batch.push_back(&s);
  const auto final_errors_m = [&](int modes) {
    Stream1Model model(g, net(8, modes), 5);
    model.set_normalization(train::fit_normalization(samples, model.geometry()));
    train::Stream1Task task(std::move(model), samples, {});
    nn::Adam adam(task.parameters(), 1e-2);
    for (int step = 0; step < 400; ++step) {
      for (nn::Parameter* p : task.parameters()) p->zero_grad();
      task.loss(batch, step < 100, false, true);
      adam.step();
    }
    const auto out = task.model().forward({&samples[0].observation});
    const Eigen::VectorXd p = nn::softmax(task.model().mode_logits());
    // Per fork side, the error of the closest mode's final mean.
    std::vector<double> best(2, 1e9);
    for (int side = 0; side < 2; ++side) {
      for (int m = 0; m < modes; ++m) {
        best[side] = std::min(best[side], (out.back().col(0).segment<2>(5 * m) - samples[side].target_m.col(9)).norm());
      }
    }
    return std::make_pair(best, p);
  };
  const auto [one, p1] = final_errors_m(1);
  const auto [two, p2] = final_errors_m(2);
  EXPECT_GT(one[0], 3.0) << "one mode: the middle, 4 m from either turn";
  EXPECT_LT(two[0], 0.5) << "two modes: one per turn";
  EXPECT_LT(two[1], 0.5);
  EXPECT_NEAR(p1[0], 1.0, 1e-12);
  EXPECT_NEAR(p2[0], 0.5, 0.15) << "each turn wins half the samples";
}

// Whether Stream1Model::from_file refuses the file once `edit` has changed its architecture.
template <typename Edit>
bool refused(model::ModelFile file, Edit edit) {
  edit(*file.mutable_architecture());
  try {
    Stream1Model::from_file(file);
  } catch (const std::runtime_error&) {
    return true;
  }
  return false;
}

TEST(Stream1Model, FileRoundTripForecastsIdenticallyAndRefusesMisfits) {
  const Stream1Geometry g{6, 4, 0.1, 3, 2, true};
  const auto windows = synthetic_windows(1, 6, 4);
  const auto samples = train::make_stream1_samples(windows, g);
  Stream1Model model(g, net(5), 2);
  model.set_normalization(train::fit_normalization(samples, model.geometry()));
  model::ModelFile file = model.to_file();
  file.set_model_id("round-trip");
  const std::string path = ::testing::TempDir() + "/stream1_round_trip.rcmodel";
  nn::write_model_file(path, file);
  Stream1Model loaded = Stream1Model::from_file(nn::read_model_file(path));
  std::vector<const Stream1Observation*> batch = {&samples[0].observation, &samples[1].observation};
  const auto a = model.forward(batch), b = loaded.forward(batch);
  for (std::size_t s = 0; s < a.size(); ++s) EXPECT_EQ(a[s], b[s]) << "step " << s;
  EXPECT_EQ(model.mode_logits(), loaded.mode_logits());
  EXPECT_EQ(loaded.modes(), 3);

  model::ModelFile other = file;
  other.mutable_architecture()->set_kind("stream2-lstm-encoder-decoder");
  EXPECT_THROW(Stream1Model::from_file(other), std::runtime_error);
  model::ModelFile bare = file;
  bare.mutable_normalization()->clear_input_std();
  EXPECT_THROW(Stream1Model::from_file(bare), std::runtime_error);
  model::ModelFile unimodal_era = file;
  unimodal_era.mutable_architecture()->clear_modes();
  EXPECT_THROW(Stream1Model::from_file(unimodal_era), std::runtime_error) << "a file from before modes names none";
  model::ModelFile recurrent = file;
  recurrent.mutable_architecture()->set_decoder("recurrent");
  EXPECT_THROW(Stream1Model::from_file(recurrent), std::runtime_error) << "its weights are of the direct decoder";
  EXPECT_TRUE(refused(file, [](auto& a) { a.set_predicted_steps(4'000'000'000u); })) << "refused before allocating a head of 4e9 steps";
  EXPECT_TRUE(refused(file, [](auto& a) { a.set_steps_per_input(2); })) << "two steps per input are 8 inputs, the file has 4";
  EXPECT_TRUE(refused(file, [](auto& a) { a.set_steps_per_input(4'000'000'000u); })) << "more steps per input than observed";
  model::ModelFile before_steps_per_input = file;
  before_steps_per_input.mutable_architecture()->clear_steps_per_input();
  EXPECT_EQ(Stream1Model::from_file(before_steps_per_input).geometry().steps_per_input, 1)
      << "files from before it read one step per input";
  Stream1Geometry two = g;
  two.steps_per_input = 2;
  Stream1Model wide(two, net(5), 3);
  wide.set_normalization(train::fit_normalization(train::make_stream1_samples(windows, two), wide.geometry()));
  const Stream1Model wide_loaded = Stream1Model::from_file(wide.to_file());
  EXPECT_EQ(wide_loaded.geometry().steps_per_input, 2);
  EXPECT_EQ(wide_loaded.network().encoder().w().cols(), 8);
  Stream1Geometry context = g;
  context.neighbours = 2;
  context.neighbour_radius_m = 12.5;
  Stream1Model with_context(context, net(5), 3);
  with_context.set_normalization(train::fit_normalization(train::make_stream1_samples(windows, context), with_context.geometry()));
  const model::ModelFile context_file = with_context.to_file();
  const Stream1Model context_loaded = Stream1Model::from_file(context_file);
  EXPECT_EQ(context_loaded.geometry().neighbours, 2);
  EXPECT_EQ(context_loaded.geometry().neighbour_radius_m, 12.5);
  EXPECT_EQ(context_loaded.network().encoder().w().cols(), 4 + 10);
  EXPECT_TRUE(refused(context_file, [](auto& a) { a.set_neighbours(3); })) << "three slots are 19 inputs, the file has 14";
  EXPECT_TRUE(refused(context_file, [](auto& a) { a.set_neighbours(4'000'000'000u); })) << "beyond the slots a model may have";
  EXPECT_TRUE(refused(context_file, [](auto& a) { a.set_neighbour_radius_m(0.0); })) << "slots without a radius";
  Stream1Geometry with_lanes = g;
  with_lanes.lane_paths = 2;
  with_lanes.lane_points = 3;
  config::MapBasedConfig lane_source;
  lane_source.set_velocity_steps(3);
  Stream1Model lanes_model(with_lanes, {5, 3, nn::DecoderKind::kDirect, 7}, 3, lane_source);
  for (nn::Parameter* p : lanes_model.parameters()) {
    if (p->name.find("head.") != std::string::npos) p->value.setRandom();  // the heads start blind to the lanes
  }
  auto lane_samples = train::make_stream1_samples(windows, with_lanes);
  for (std::size_t k = 0; k < lane_samples.size(); ++k) lane_samples[k].observation.lanes.setConstant(0.1 * static_cast<double>(k % 7));
  lanes_model.set_normalization(train::fit_normalization(lane_samples, lanes_model.geometry()));
  const model::ModelFile lanes_file = lanes_model.to_file();
  Stream1Model lanes_loaded = Stream1Model::from_file(lanes_file);
  EXPECT_EQ(lanes_loaded.geometry().lane_paths, 2);
  EXPECT_EQ(lanes_loaded.geometry().lane_points, 3);
  EXPECT_EQ(lanes_loaded.network_shape().lane_hidden_size, 7);
  EXPECT_EQ(lanes_loaded.lane_map_based().velocity_steps(), 3) << "served lanes are made as trained";
  ASSERT_NE(lanes_loaded.network().context_encoder(), nullptr);
  EXPECT_EQ(lanes_loaded.network().context_encoder()->input_size(), 2 * (2 + 6));
  const std::vector<const Stream1Observation*> lane_batch = {&lane_samples[1].observation, &lane_samples[2].observation};
  const auto la = lanes_model.forward(lane_batch), lb = lanes_loaded.forward(lane_batch);
  for (std::size_t s = 0; s < la.size(); ++s) EXPECT_EQ(la[s], lb[s]) << "step " << s;
  Stream1Observation blind = lane_samples[1].observation;
  blind.lanes.setZero();
  const auto lc = lanes_loaded.forward({&blind, &lane_samples[2].observation});
  EXPECT_GT((lc[3].col(0) - lb[3].col(0)).cwiseAbs().maxCoeff(), 1e-6) << "the lanes change the forecast";
  EXPECT_TRUE(refused(lanes_file, [](auto& a) { a.set_lane_paths(3); })) << "three paths' normalization is not in the file";
  EXPECT_TRUE(refused(lanes_file, [](auto& a) { a.set_lane_points(5); })) << "more points than the horizon's 4 steps";
  EXPECT_TRUE(refused(lanes_file, [](auto& a) { a.set_lane_hidden_size(0); })) << "lanes without their layer";
  model::ModelFile lanes_recurrent = lanes_file;
  lanes_recurrent.mutable_architecture()->set_decoder("recurrent");
  EXPECT_THROW(Stream1Model::from_file(lanes_recurrent), std::runtime_error) << "only the direct head reads lanes";
  model::ModelFile wider = file;
  wider.mutable_architecture()->set_hidden_size(6);
  try {
    Stream1Model::from_file(wider);
    FAIL() << "a 6-wide architecture over 5-wide weights must not load";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("encoder.W"), std::string::npos) << e.what();
  }
}

// Served with the tracks of the agents around each (as the stage and the evaluation give them), a
// model with graph context forecasts what it gives on the training samples of the same windows;
// the context changes the forecasts, and none given reads as empty slots.
TEST(Stream1SampleExport, WritesEverySamplesInputsVelocityAndTargetsAndTheUntrainedModel) {
  const Stream1Geometry g{6, 4, 0.1, 3, 2, true};
  const auto samples = train::make_stream1_samples(synthetic_windows(1, 6, 4), g);
  ASSERT_GE(samples.size(), 3u);
  const std::vector<train::Stream1Sample> train(samples.begin(), samples.end() - 1), validation(samples.end() - 1, samples.end());
  Stream1Model model(g, net(5), 2);
  model.set_normalization(train::fit_normalization(train, model.geometry()));
  const std::string folder = ::testing::TempDir() + "/stream1_export";
  std::filesystem::remove_all(folder);
  const auto n = train::export_stream1_samples(train, validation, g, model.to_file(), folder);
  EXPECT_EQ(n.train, train.size());
  EXPECT_EQ(n.validation, 1u);
  // The arrays' sizes: numpy's header (128 bytes for these shapes) and float32 values.
  const auto values = [&](const std::string& name) { return (std::filesystem::file_size(folder + "/" + name) - 128) / sizeof(float); };
  const auto width = static_cast<std::size_t>(stream1_input_size(g)), steps_in = static_cast<std::size_t>(encoder_steps(g));
  EXPECT_EQ(values("train_inputs.npy"), train.size() * steps_in * width);
  EXPECT_EQ(values("train_velocity.npy"), train.size() * 2);
  EXPECT_EQ(values("train_targets.npy"), train.size() * 4 * 2);
  EXPECT_EQ(values("validation_targets.npy"), 4u * 2);
  // The model is the one given, normalization and all: it forecasts as that one does.
  Stream1Model written = Stream1Model::from_file(nn::read_model_file(folder + "/model.rcmodel"));
  const std::vector<const Stream1Observation*> batch = {&validation[0].observation};
  EXPECT_EQ(written.forward(batch), model.forward(batch));
}

TEST(Stream1Predictor, ServesGraphContextAsTrainedOnIt) {
  config::SyntheticConfig c;
  c.set_agents(30);
  c.set_duration_s(8);
  c.set_warmup_s(10);
  c.set_seed(3);
  const auto windows = data::make_windows(data::generate_synthetic_scene(c).scene, {6, 4, 5, 15.0});
  Stream1Geometry g{6, 4, 0.1, 3, 2, true};
  g.neighbours = 3;
  g.neighbour_radius_m = 15.0;
  const auto samples = train::make_stream1_samples(windows, g);
  Stream1Model model(g, net(6), 5);
  model.set_normalization(train::fit_normalization(samples, model.geometry()));
  std::vector<const Stream1Observation*> batch;
  for (const auto& s : samples) batch.push_back(&s.observation);
  const auto out = model.forward(batch);
  const Eigen::MatrixXd logits = model.mode_logits();
  Stream1Predictor served(Stream1Model::from_file(model.to_file()), "context");
  EXPECT_EQ(served.neighbour_reach().radius_m, 15.0);
  EXPECT_EQ(served.neighbour_reach().count, 3u);
  std::vector<const data::TrajectoryWindow*> pointers;
  for (const auto& w : windows) pointers.push_back(&w);
  const eval::WindowTracks t = eval::window_tracks(pointers, 100'000'000, true);
  const auto with = served.predict(t.track_pointers, {100'000'000, 4}, t.neighbour_pointers);
  const auto without = served.predict(t.track_pointers, {100'000'000, 4}, {});
  std::size_t with_neighbours = 0, changed = 0;
  for (std::size_t k = 0; k < windows.size(); ++k) {
    ASSERT_TRUE(with[k] && without[k]);
    Eigen::Index best = 0;
    logits.col(static_cast<Eigen::Index>(k)).maxCoeff(&best);
    for (int s = 0; s < 4; ++s) {
      const Eigen::Vector2d mean = out[static_cast<std::size_t>(s)].block<2, 1>(5 * best, static_cast<Eigen::Index>(k));
      const Eigen::Vector2d world = samples[k].observation.frame.to_world(mean);
      EXPECT_NEAR(with[k]->most_likely().steps[static_cast<std::size_t>(s)].mean_x_m, world.x(), 2e-3) << "window " << k;
      EXPECT_NEAR(with[k]->most_likely().steps[static_cast<std::size_t>(s)].mean_y_m, world.y(), 2e-3) << "window " << k;
    }
    if (windows[k].neighbours_m.rows() > 0) ++with_neighbours;
    if (std::abs(with[k]->most_likely().steps.back().mean_x_m - without[k]->most_likely().steps.back().mean_x_m) > 1e-4) ++changed;
  }
  EXPECT_GT(with_neighbours, windows.size() / 2) << "30 agents on a road: most have a neighbour within 15 m";
  EXPECT_GE(changed, with_neighbours / 2) << "the context reaches the forecast";
  EXPECT_THROW(served.predict(t.track_pointers, {100'000'000, 4}, {{}}), std::invalid_argument) << "one list for many tracks";
}

// Windows of a synthetic scene (observe 6, forecast 4 steps) and an untrained three-mode model
// normalized on them.
struct SmallModel {
  Stream1Geometry g{6, 4, 0.1, 3, 2, true};
  std::vector<train::Stream1Sample> samples = train::make_stream1_samples(synthetic_windows(1, 6, 4), g);
  Stream1Model model{g, net(5), 2};
  SmallModel() { model.set_normalization(train::fit_normalization(samples, model.geometry())); }
};

// After calibration 86.5 % of the windows' true positions lie inside the most likely mode's 2-sigma
// ellipse at every step (an untrained model's sigmas are far off: about 1 m against errors of
// metres or centimetres), and the scale travels in the model file.
TEST(SigmaCalibration, TwoSigmaHoldsWhatAGaussianPromisesAtEveryStep) {
  SmallModel small;
  const auto& samples = small.samples;
  Stream1Model& model = small.model;
  ASSERT_GE(samples.size(), 200u);
  const auto coverage = [&](Stream1Model& m) {
    std::vector<const Stream1Observation*> batch;
    for (const auto& s : samples) batch.push_back(&s.observation);
    const auto out = m.forward(batch);
    std::vector<double> inside(4, 0.0);
    for (std::size_t j = 0; j < samples.size(); ++j) {
      Eigen::Index best = 0;
      m.mode_logits().col(static_cast<Eigen::Index>(j)).maxCoeff(&best);
      for (int s = 0; s < 4; ++s) {
        const nn::Gaussian2 a =
            nn::gaussian_from_raw(out[static_cast<std::size_t>(s)].col(static_cast<Eigen::Index>(j)).segment<5>(5 * best));
        const Eigen::Vector2d t = samples[j].target_m.col(s);
        inside[static_cast<std::size_t>(s)] += nn::mahalanobis2(a, t.x(), t.y()) <= 4.0;
      }
    }
    for (double& v : inside) v /= static_cast<double>(samples.size());
    return inside;
  };
  const std::vector<double> before = coverage(model);
  double off = 0;
  for (double v : before) off = std::max(off, std::abs(v - train::kTwoSigmaCoverage));
  EXPECT_GT(off, 0.05) << "uncalibrated, the ellipses are off";
  train::MahalanobisPool pool(4);
  pool.add(model, samples);
  const Eigen::VectorXd scale = model.sigma_scale().cwiseProduct(pool.correction());
  model.set_sigma_scale(scale);
  const std::vector<double> after = coverage(model);
  for (int s = 0; s < 4; ++s) EXPECT_NEAR(after[static_cast<std::size_t>(s)], train::kTwoSigmaCoverage, 0.01) << "step " << s;
  const Stream1Model loaded = Stream1Model::from_file(model.to_file());
  EXPECT_LT((loaded.sigma_scale() - scale).cwiseAbs().maxCoeff(), 1e-12);
  model::ModelFile short_scale = model.to_file();
  short_scale.mutable_normalization()->mutable_sigma_scale()->RemoveLast();
  EXPECT_THROW(Stream1Model::from_file(short_scale), std::runtime_error) << "one factor per step";
}

TEST_P(Stream1Decoders, InferenceGivesWhatTheModelsForwardGivesToFloatPrecision) {
  SmallModel small;
  const auto& samples = small.samples;
  Stream1Model model(small.g, net(5, 3, GetParam()), 2);
  model.set_normalization(train::fit_normalization(samples, model.geometry()));
  ASSERT_GE(samples.size(), 8u);
  Stream1Inference inference(model);
  for (const std::size_t n : {std::size_t{8}, std::size_t{3}}) {
    std::vector<const Stream1Observation*> batch;
    for (std::size_t j = 0; j < n; ++j) batch.push_back(&samples[j].observation);
    const auto expected = model.forward(batch);
    inference.run(batch);
    for (std::size_t j = 0; j < n; ++j) {
      const Stream1Inference::Gaussians got = inference.gaussians(static_cast<Eigen::Index>(j));
      ASSERT_EQ(got.rows(), 3 * 4) << "3 modes of 4 steps";
      for (int m = 0; m < 3; ++m) {
        for (int s = 0; s < 4; ++s) {
          const nn::Gaussian2 want = nn::gaussian_from_raw(
              expected[static_cast<std::size_t>(s)].col(static_cast<Eigen::Index>(j)).segment(kGaussianOutputs * m, kGaussianOutputs));
          const auto row = got.row(m * 4 + s).cast<double>();
          EXPECT_NEAR(row(0), want.mu_x, 1e-4) << n << " agents, agent " << j << ", mode " << m << ", step " << s;
          EXPECT_NEAR(row(1), want.mu_y, 1e-4);
          EXPECT_NEAR(row(2), want.sigma_x, 1e-4 * want.sigma_x);
          EXPECT_NEAR(row(3), want.sigma_y, 1e-4 * want.sigma_y);
          EXPECT_NEAR(row(4), want.rho, 1e-5);
        }
      }
    }
    EXPECT_LT((inference.mode_logits().cast<double>() - model.mode_logits()).cwiseAbs().maxCoeff(), 1e-5) << n << " agents";
  }
}

// With modes on paths, a mode whose lane slot holds a path is measured from it (its points joined
// by straight lines from the agent), the others from constant velocity; the served arithmetic
// gives the same.
TEST(Stream1Model, ModesOnPathsAreMeasuredFromTheirPaths) {
  Stream1Geometry g{6, 4, 0.1, 3, 2, true};
  g.lane_paths = 2;
  g.lane_points = 2;  // at steps 1 and 3
  g.lane_modes = true;
  EXPECT_EQ(lane_point_step(g, 0), 1);
  EXPECT_EQ(lane_point_step(g, 1), 3);
  Stream1Model model(g, {5, 3, nn::DecoderKind::kDirect, 4}, 2);
  auto samples = train::make_stream1_samples(synthetic_windows(1, 6, 4), g);
  ASSERT_GE(samples.size(), 2u);
  Stream1Observation& on_path = samples[0].observation;
  on_path.lanes << 1.0, 0.7, 2.0, 1.0, 6.0, -1.0,  // slot 0: a path through (2, 1) at step 1 and (6, -1) at step 3
      0.0, 0.0, 0.0, 0.0, 0.0, 0.0;                // slot 1: none
  Eigen::Matrix2Xd path;
  ASSERT_TRUE(lane_reference_m(on_path, g, 0, path));
  EXPECT_FALSE(lane_reference_m(on_path, g, 1, path)) << "an empty slot";
  EXPECT_FALSE(lane_reference_m(on_path, g, 2, path)) << "a free mode";
  ASSERT_TRUE(lane_reference_m(on_path, g, 0, path));
  const Eigen::Matrix2Xd want = (Eigen::Matrix2Xd(2, 4) << 1.0, 2.0, 4.0, 6.0, 0.5, 1.0, 0.0, -1.0).finished();
  EXPECT_LT((path - want).cwiseAbs().maxCoeff(), 1e-12) << path;
  for (nn::Parameter* p : model.parameters()) {
    if (p->name.rfind("direct_head.", 0) == 0) p->value.setZero();  // raw outputs 0: every mean is its reference
  }
  const std::vector<const Stream1Observation*> batch = {&on_path, &samples[1].observation};
  const auto out = model.forward(batch);
  for (int s = 0; s < 4; ++s) {
    const Eigen::VectorXd o = out[static_cast<std::size_t>(s)].col(0);
    EXPECT_LT((o.segment<2>(0) - want.col(s)).norm(), 1e-12) << "mode 0 on its path, step " << s;
    EXPECT_LT((o.segment<2>(5) - reference_m(on_path, g, s)).norm(), 1e-12) << "mode 1: its slot is empty";
    EXPECT_LT((o.segment<2>(10) - reference_m(on_path, g, s)).norm(), 1e-12) << "mode 2 is free";
  }
  Stream1Inference inference(model);
  inference.run(batch);
  for (Eigen::Index j = 0; j < 2; ++j) {
    const Stream1Inference::Gaussians got = inference.gaussians(j);
    for (int m = 0; m < 3; ++m) {
      for (int s = 0; s < 4; ++s) {
        const Eigen::Vector2d mean = out[static_cast<std::size_t>(s)].col(j).segment<2>(5 * m);
        EXPECT_NEAR(got(m * 4 + s, 0), mean.x(), 1e-5) << "agent " << j << " mode " << m << " step " << s;
        EXPECT_NEAR(got(m * 4 + s, 1), mean.y(), 1e-5) << "agent " << j << " mode " << m << " step " << s;
      }
    }
  }
  EXPECT_TRUE(Stream1Model::from_file(model.to_file()).geometry().lane_modes);
}

TEST(Stream1Predictor, ForecastsRotateAndMoveWithTheWorld) {
  const Stream1Geometry g{6, 4, 0.1, 3, 2, true};
  Stream1Model model(g, net(5), 2);
  const auto samples = train::make_stream1_samples(synthetic_windows(1, 6, 4), g);
  model.set_normalization(train::fit_normalization(samples, model.geometry()));
  Stream1Predictor predictor(std::move(model), "m");
  Eigen::Matrix2Xd track = straight(8, 12.0, 0.0);
  track(1, 7) += 0.3;  // a swerve, so the forecast is not symmetric
  const double turn = 1.1;
  Eigen::Matrix2d r;
  r << std::cos(turn), -std::sin(turn), std::sin(turn), std::cos(turn);
  const Eigen::Vector2d shift(250, -40);
  const Eigen::Matrix2Xd moved = (r * track).colwise() + shift;
  const auto t1 = as_track(track), t2 = as_track(moved);
  const forecast::Track short_track = as_track(straight(3, 1, 0));
  const auto f = predictor.predict({&t1, &t2, &short_track}, {100'000'000, 3}, {});
  ASSERT_TRUE(f[0] && f[1]);
  EXPECT_FALSE(f[2]) << "3 samples are too few for 6 observed steps";
  ASSERT_EQ(f[0]->modes.size(), 3u);
  EXPECT_EQ(f[0]->method, "m");
  double total = 0;
  for (std::size_t m = 0; m < 3; ++m) {
    total += f[0]->modes[m].probability;
    if (m > 0) {
      EXPECT_GE(f[0]->modes[m - 1].probability, f[0]->modes[m].probability) << "most likely first";
    }
    EXPECT_NEAR(f[0]->modes[m].probability, f[1]->modes[m].probability, 1e-6) << "the same odds wherever the road lies";
    ASSERT_EQ(f[0]->modes[m].steps.size(), 3u) << "the request's horizon, under the model's";
    for (int s = 0; s < 3; ++s) {
      const auto& a = f[0]->modes[m].steps[s];
      const auto& b = f[1]->modes[m].steps[s];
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
  EXPECT_NEAR(total, 1.0, 1e-9);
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
  const auto train = train::make_stream1_samples(synthetic_windows(1, 8, 6), g);
  const auto validation = train::make_stream1_samples(synthetic_windows(2, 8, 6), g);
  auto make_task = [&] {
    Stream1Model m(g, net(8), 4);
    m.set_normalization(train::fit_normalization(train, m.geometry()));
    return train::Stream1Task(std::move(m), train, validation);
  };
  train::Stream1Task whole_task = make_task();
  const double before = whole_task.validate().loss;
  train::Trainer whole(small_schedule(90), whole_task);
  std::vector<model::ModelFile> checkpoints;
  const train::TrainingResult r = whole.train(nullptr, [&](const model::ModelFile& f) { checkpoints.push_back(f); });
  EXPECT_EQ(r.steps_done, 90);
  EXPECT_LT(r.best_validation_score, before - 1.0) << "validation NLL from " << before;
  ASSERT_GE(checkpoints.size(), 3u);
  const model::ModelFile& final_state = checkpoints.back();

  // Stop at step 30 (the first checkpoint), resume, and end exactly where the whole run ended.
  train::Stream1Task resumed_task = make_task();
  train::Trainer resumed(small_schedule(90), resumed_task);
  resumed.resume(checkpoints.front());
  std::vector<model::ModelFile> later;
  resumed.train(nullptr, [&](const model::ModelFile& f) { later.push_back(f); });
  ASSERT_FALSE(later.empty());
  EXPECT_EQ(nn::weights_checksum(later.back()), nn::weights_checksum(final_state)) << "the same weights, bit for bit";
  model::ModelFile not_a_checkpoint = r.best;
  not_a_checkpoint.clear_training_state();
  train::Stream1Task other = make_task();
  EXPECT_THROW(train::Trainer(small_schedule(90), other).resume(not_a_checkpoint), std::runtime_error);
}

// Selected by the most likely mode's FDE: the kept model is the curve's least, the curve has one
// point per validation, and the errors are metres against the recorded future: the served
// predictor (float, world frame) on the same windows measures the same ADE and FDE.
TEST(Trainer, KeepsTheModelOfTheLeastChosenErrorWithItsCurve) {
  const Stream1Geometry g{8, 6, 0.1, 3, 2, true};
  const auto train = train::make_stream1_samples(synthetic_windows(1, 8, 6), g);
  const auto validation_windows = synthetic_windows(2, 8, 6);
  const auto validation = train::make_stream1_samples(validation_windows, g);
  Stream1Model m(g, net(8), 4);
  m.set_normalization(train::fit_normalization(train, m.geometry()));
  train::ModeTraining by_fde;
  by_fde.select_best_by = "fde_m";
  train::Stream1Task task(std::move(m), train, validation, {}, by_fde);
  const train::TrainingResult r = train::Trainer(small_schedule(90), task).train(nullptr, nullptr);
  ASSERT_EQ(r.curve.size(), 3u) << "validations at steps 30, 60 and 90";
  double least = std::numeric_limits<double>::infinity();
  int least_step = 0;
  for (const train::CurvePoint& p : r.curve) {
    EXPECT_TRUE(std::isfinite(p.train_loss)) << "step " << p.step;
    ASSERT_EQ(p.validation.errors.size(), 3u);
    EXPECT_LE(p.validation.errors.at("min_fde_m"), p.validation.errors.at("fde_m") + 1e-12);
    if (p.validation.errors.at("fde_m") < least) {
      least = p.validation.errors.at("fde_m");
      least_step = p.step;
    }
  }
  EXPECT_EQ(r.best_validation_score, least);
  EXPECT_EQ(r.best_step, least_step);

  train::Stream1Task kept(Stream1Model::from_file(r.best), train, validation);
  train::ModeTraining by_nothing_measured;
  by_nothing_measured.select_best_by = "lateral_error_m";
  train::Stream1Task unmeasured(Stream1Model::from_file(r.best), train, validation, {}, by_nothing_measured);
  EXPECT_THROW(train::Trainer(small_schedule(90), unmeasured), std::invalid_argument);
  const train::ValidationScore score = kept.validate();
  EXPECT_NEAR(score.errors.at("fde_m"), least, 1e-12) << "the file written is the model scored";
  Stream1Predictor served(Stream1Model::from_file(r.best), "kept");
  std::vector<forecast::Track> tracks;
  for (const auto& w : validation_windows) tracks.push_back(as_track(w.observed_m));
  std::vector<const forecast::Track*> pointers;
  for (const auto& t : tracks) pointers.push_back(&t);
  const auto predictions = served.predict(pointers, {100'000'000, 6}, {});
  double ade = 0, fde = 0;
  for (std::size_t k = 0; k < validation_windows.size(); ++k) {
    ASSERT_TRUE(predictions[k]);
    const auto& steps = predictions[k]->most_likely().steps;
    for (int s = 0; s < 6; ++s) {
      const double e = std::hypot(steps[static_cast<std::size_t>(s)].mean_x_m - validation_windows[k].future_m(0, s),
                                  steps[static_cast<std::size_t>(s)].mean_y_m - validation_windows[k].future_m(1, s));
      ade += e / 6;
      if (s == 5) fde += e;
    }
  }
  const double n = static_cast<double>(validation_windows.size());
  EXPECT_NEAR(ade / n, score.errors.at("ade_m"), 1e-3);
  EXPECT_NEAR(fde / n, score.errors.at("fde_m"), 1e-3);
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
  auto samples = train::make_stream1_samples(windows, g);
  const auto stats = train::attach_cluster_targets(samples, windows, {scene}, config::GraphConfig(), config::SpectrumConfig(),
                                                   train::persistence_spectral_forecast());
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

// The paper's spectral clustering, k-means on the forecast coordinates within each component: on
// the chain's two smallest eigenvectors, two clusters per component are the bisection's pairs;
// as many clusters as agents leave each alone, so nothing is a target.
TEST(ClusterTargets, KMeansOnTheEigenvectorsWithinEachComponent) {
  const core::Scene scene = chain_scene();
  const auto windows = data::make_windows(scene, {6, 4, 100});
  const Stream1Geometry g{6, 4, 0.1, 3, 2, true};
  config::SpectrumConfig two;
  two.set_k(2);
  auto bisected = train::make_stream1_samples(windows, g);
  train::attach_cluster_targets(bisected, windows, {scene}, config::GraphConfig(), two, train::persistence_spectral_forecast());
  config::SpectralRegularizationConfig kmeans;
  kmeans.set_clustering(config::SpectralRegularizationConfig::KMEANS_EIGENVECTORS);
  auto clustered = train::make_stream1_samples(windows, g);
  const auto stats = train::attach_cluster_targets(clustered, windows, {scene}, config::GraphConfig(), two,
                                                   train::persistence_spectral_forecast(), kmeans);
  EXPECT_EQ(stats.steps_with_target, 4u * 4u);
  for (std::size_t k = 0; k < windows.size(); ++k) {
    EXPECT_EQ(clustered[k].cluster_valid, bisected[k].cluster_valid) << "agent " << windows[k].agent;
    EXPECT_EQ(clustered[k].cluster_centre_m, bisected[k].cluster_centre_m) << "agent " << windows[k].agent;
  }
  kmeans.set_clusters(4);
  auto alone = train::make_stream1_samples(windows, g);
  EXPECT_EQ(
      train::attach_cluster_targets(alone, windows, {scene}, config::GraphConfig(), two, train::persistence_spectral_forecast(), kmeans)
          .steps_with_target,
      0u)
      << "four clusters of the four cars";
  config::SpectrumConfig one;
  one.set_k(1);
  EXPECT_THROW(train::attach_cluster_targets(alone, windows, {scene}, config::GraphConfig(), one, train::persistence_spectral_forecast()),
               std::invalid_argument)
      << "no Fiedler coordinate to cluster on";
}

TEST(Stream1Task, RegularizedLossGradientChecks) {
  const core::Scene scene = chain_scene();
  const auto windows = data::make_windows(scene, {6, 4, 100});
  const Stream1Geometry g{6, 4, 0.1, 3, 2, true};
  auto samples = train::make_stream1_samples(windows, g);
  train::attach_cluster_targets(samples, windows, {scene}, config::GraphConfig(), config::SpectrumConfig(),
                                train::persistence_spectral_forecast());
  config::SpectralRegularizationConfig r;
  r.set_enabled(true);
  r.set_b1(0.7);
  r.set_b2(1.3);
  Stream1Model m(g, net(3), 9);
  m.set_normalization(train::fit_normalization(samples, m.geometry()));
  train::Stream1Task plain(Stream1Model::from_file(m.to_file()), samples, {});
  train::Stream1Task task(std::move(m), samples, {}, r);
  std::vector<const train::Stream1Sample*> batch;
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
  Stream1Model model(g, net(4), 2);
  model.set_normalization(train::fit_normalization(train::make_stream1_samples(synthetic_windows(1, 6, 4), g), model.geometry()));
  FallbackPredictor p(std::make_unique<Stream1Predictor>(std::move(model), "m"),
                      std::make_unique<forecast::ConstantVelocityPredictor>(forecast::ConstantVelocityParameters{}));
  const auto long_track = as_track(straight(8, 10, 0)), short_track = as_track(straight(2, 10, 0));
  const auto f = p.predict({&short_track, &long_track}, {100'000'000, 4}, {});
  ASSERT_TRUE(f[0] && f[1]);
  ASSERT_EQ(f[0]->modes.size(), 1u) << "the baseline has one mode";
  EXPECT_NEAR(f[0]->most_likely().steps[3].mean_x_m, 1.0 + 4.0, 1e-9) << "constant velocity for the short track";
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
  const auto f = p->predict({&track}, {100'000'000, c.horizon_steps()}, {});
  ASSERT_TRUE(f[0]);
  EXPECT_EQ(f[0]->modes.size(), 6u) << "the shipped model has six modes";
  EXPECT_EQ(f[0]->most_likely().steps.size(), static_cast<std::size_t>(c.horizon_steps()));
  EXPECT_NEAR(f[0]->most_likely().steps[29].mean_x_m, track.back().x_m + 60 * std::cos(0.5), 10.0) << "20 m/s for 3 s, give or take";
  // Asked for the two most likely modes (published_modes): the first two of all six, as they were.
  const auto two = p->predict({&track}, {100'000'000, c.horizon_steps(), 2}, {});
  ASSERT_TRUE(two[0]);
  ASSERT_EQ(two[0]->modes.size(), 2u);
  for (std::size_t m = 0; m < 2; ++m) {
    EXPECT_EQ(two[0]->modes[m].probability, f[0]->modes[m].probability);
    EXPECT_EQ(two[0]->modes[m].steps[29].mean_x_m, f[0]->modes[m].steps[29].mean_x_m);
    EXPECT_EQ(two[0]->modes[m].steps[29].rho, f[0]->modes[m].steps[29].rho);
  }
  EXPECT_LT(two[0]->modes[0].probability + two[0]->modes[1].probability, 1.0) << "the model's, not renormalized";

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
}  // namespace roadcast::inference

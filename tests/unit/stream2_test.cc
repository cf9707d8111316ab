#include <random>

#include <gtest/gtest.h>

#include "data/synthetic_scene.h"
#include "data/trajectory_window.h"
#include "gradient_check.h"
#include "inference/spectrum_predictor_factory.h"
#include "inference/stream2_spectrum_predictor.h"
#include "nn/model_file.h"
#include "train/scene_embeddings.h"
#include "train/stream2_task.h"
#include "train/trainer.h"

namespace roadcast::inference {
namespace {

struct Data {
  std::vector<data::TrajectoryWindow> windows;
  std::vector<Stream2Sample> samples;
};

Data synthetic_stream2(std::uint64_t seed) {
  config::SyntheticConfig c;
  c.set_agents(40);
  c.set_duration_s(8);
  c.set_warmup_s(10);
  c.set_density_per_km_lane(40);  // dense enough for components of several agents
  c.set_seed(seed);
  const core::Scene scene = data::generate_synthetic_scene(c).scene;
  Data d;
  d.windows = data::make_windows(scene, {8, 6, 4});
  d.samples = train::make_stream2_samples(d.windows,
                                          {{scene.name, train::scene_embeddings(scene, config::GraphConfig(), config::SpectrumConfig())}});
  return d;
}

TEST(Stream2Samples, TheAgentsAlignedCoordinatesOverItsWindow) {
  const Data d = synthetic_stream2(1);
  ASSERT_EQ(d.samples.size(), d.windows.size());
  ASSERT_FALSE(d.samples.empty());
  const Stream2Sample& s = d.samples.front();
  EXPECT_EQ(s.observed.rows(), 4) << "k = 4 coordinates";
  EXPECT_EQ(s.observed.cols(), 8);
  EXPECT_EQ(s.future.cols(), 6);
  // Column 0 is the component indicator 1/sqrt(n): positive for every agent, 1 for a lone one.
  for (const auto& x : d.samples) EXPECT_GT(x.observed(0, 0), 0.0);
  EXPECT_THROW(train::make_stream2_samples(d.windows, {}), std::invalid_argument);
}

TEST(Stream2Model, GradientCheckAndFileRoundTripWithEitherDecoder) {
  const Data d = synthetic_stream2(1);
  for (const nn::DecoderKind decoder : {nn::DecoderKind::kRecurrent, nn::DecoderKind::kDirect}) {
    SCOPED_TRACE(nn::decoder_name(decoder));
    Stream2Model model(4, 8, 6, 0.1, 3, decoder, 5);
    std::vector<Stream2Sample> few(d.samples.begin(), d.samples.begin() + 3);
    train::Stream2Task task(std::move(model), few, few);
    std::vector<std::size_t> batch = {0, 1, 2};
    task.train_loss(batch, false, true);
    for (nn::Parameter* p : task.parameters()) {
      const Eigen::MatrixXd analytic = p->grad;
      EXPECT_LT(nn::worst_relative_error(p->value, analytic, [&] { return task.train_loss(batch, false, false); }), 1e-3) << p->name;
      p->zero_grad();
    }
    model::ModelFile file = task.to_file();
    file.set_model_id("s2");
    EXPECT_EQ(file.architecture().decoder(), nn::decoder_name(decoder));
    const std::string path = ::testing::TempDir() + "/stream2.rcmodel";
    nn::write_model_file(path, file);
    train::Stream2Task loaded(Stream2Model::from_file(nn::read_model_file(path)), few, few);
    EXPECT_EQ(loaded.validate().loss, task.validate().loss);
    EXPECT_EQ(Stream2Model::from_file(file).decoder(), decoder);
    // A file from before the choice names no decoder: recurrent, and a direct one's weights misfit it.
    model::ModelFile unnamed = file;
    unnamed.mutable_architecture()->clear_decoder();
    if (decoder == nn::DecoderKind::kRecurrent) {
      EXPECT_EQ(Stream2Model::from_file(unnamed).decoder(), nn::DecoderKind::kRecurrent);
    } else {
      EXPECT_THROW(Stream2Model::from_file(unnamed), std::runtime_error);
    }
    model::ModelFile unknown = file;
    unknown.mutable_architecture()->set_decoder("transformer");
    EXPECT_THROW(Stream2Model::from_file(unknown), std::runtime_error);
    file.mutable_architecture()->set_kind("stream1-lstm-encoder-decoder");
    EXPECT_THROW(Stream2Model::from_file(file), std::runtime_error);
  }
}

TEST(Stream2Task, TrainingLowersTheValidationErrorReproducibly) {
  const Data train = synthetic_stream2(1), validation = synthetic_stream2(2);
  auto run = [&] {
    train::Stream2Task task(Stream2Model(4, 8, 6, 0.1, 8, nn::DecoderKind::kRecurrent, 3), train.samples, validation.samples);
    config::TrainingSchedule s;
    s.set_steps(150);
    s.set_warm_up_steps(0);
    s.set_batch_size(32);
    s.set_time_budget_s(0);
    s.set_checkpoint_every_steps(0);
    s.set_validate_every_steps(50);
    const double before = task.validate().loss;
    const train::TrainingResult r = train::Trainer(s, task).train(nullptr, nullptr);
    return std::make_pair(before, r.best_validation_score);
  };
  const auto [before, after] = run();
  EXPECT_LT(after, 0.5 * before) << "validation MSE from " << before;
  EXPECT_EQ(run().second, after) << "the same seed trains the same";
  EXPECT_GT(train::Stream2Task::persistence_squared_error(validation.samples), 0.0);
}

// 20 observations at 0.1 s of agents 1 and 2, with agent 3 only in the last 5.
std::deque<forecast::SpectrumObservation> spectral_history(int k) {
  std::deque<forecast::SpectrumObservation> h;
  for (int t = 0; t < 20; ++t) {
    forecast::SpectrumObservation o;
    o.stamp_ns = t * 100'000'000LL;
    o.sequence = static_cast<std::uint64_t>(t);
    o.ids = t >= 15 ? std::vector<core::AgentId>{1, 2, 3} : std::vector<core::AgentId>{1, 2};
    o.embedding = Eigen::MatrixXd::Constant(static_cast<Eigen::Index>(o.ids.size()), k, 0.5 + 0.01 * t);
    o.theta_rate.assign(o.ids.size(), 0.2);
    h.push_back(o);
  }
  return h;
}

TEST(Stream2SpectrumPredictor, ForecastsAgentsSeenLongEnoughAndHoldsTheRest) {
  Stream2SpectrumPredictor p(Stream2Model(4, 20, 30, 0.1, 6, nn::DecoderKind::kRecurrent, 1), "s2");
  const auto h = spectral_history(4);
  const forecast::SpectrumForecast f = p.predict(h, 10, 100'000'000);
  ASSERT_EQ(f.embedding.size(), 10u);
  ASSERT_EQ(f.ids, (std::vector<core::AgentId>{1, 2, 3}));
  const Eigen::MatrixXd& last = h.back().embedding;
  EXPECT_GT((f.embedding[9].row(0) - last.row(0)).norm(), 1e-6) << "agent 1 forecast by the model";
  EXPECT_EQ(f.embedding[9].row(2), last.row(2)) << "agent 3, seen 5 times, keeps persistence";
  EXPECT_EQ(f.theta_rate[9], h.back().theta_rate) << "theta' held";
  const auto other_k = spectral_history(3);
  EXPECT_EQ(p.predict(other_k, 10, 100'000'000).embedding[9], other_k.back().embedding) << "another k: persistence";
}

// Served = trained: 150 agents (more than one pass of the served network), each with its own
// coordinates, some in rows that move from frame to frame; every forecast step of every agent
// equals the training network's forward (double) on its observed window, to float rounding.
class Stream2Served : public ::testing::TestWithParam<nn::DecoderKind> {};

TEST_P(Stream2Served, WhatTheModelForwardsForEveryAgent) {
  constexpr int kK = 3, kObserved = 20, kPredicted = 30, kAgents = 150;
  Stream2Model model(kK, kObserved, kPredicted, 0.1, 16, GetParam(), 7);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noise(0.0, 0.3);
  std::deque<forecast::SpectrumObservation> h;
  std::vector<Eigen::MatrixXd> observed(kAgents, Eigen::MatrixXd(kK, kObserved));
  for (int t = 0; t < kObserved; ++t) {
    forecast::SpectrumObservation o;
    o.stamp_ns = t * 100'000'000LL;
    o.sequence = static_cast<std::uint64_t>(t);
    o.embedding.resize(kAgents, kK);
    for (int r = 0; r < kAgents; ++r) {
      const int a = (r + t * 7) % kAgents;  // agent a in row r at frame t
      o.ids.push_back(static_cast<core::AgentId>(100 + a));
      for (int j = 0; j < kK; ++j) o.embedding(r, j) = observed[static_cast<std::size_t>(a)](j, t) = noise(rng);
    }
    o.theta_rate.assign(kAgents, 0.0);
    h.push_back(o);
  }
  Stream2SpectrumPredictor served(Stream2Model::from_file(model.to_file()), "s2");
  const forecast::SpectrumForecast f = served.predict(h, kPredicted, 100'000'000);
  std::vector<const Eigen::MatrixXd*> batch;
  for (const auto& m : observed) batch.push_back(&m);
  const std::vector<Eigen::MatrixXd> want = model.forward(batch);
  ASSERT_EQ(f.embedding.size(), static_cast<std::size_t>(kPredicted));
  for (int r = 0; r < kAgents; ++r) {
    const auto a = static_cast<Eigen::Index>(f.ids[static_cast<std::size_t>(r)] - 100);
    EXPECT_EQ(f.methods[static_cast<std::size_t>(r)], "s2");
    for (int s = 0; s < kPredicted; ++s) {
      EXPECT_LT(
          (f.embedding[static_cast<std::size_t>(s)].row(r).transpose() - want[static_cast<std::size_t>(s)].col(a)).cwiseAbs().maxCoeff(),
          1e-5)
          << "agent " << a << " step " << s;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Stream2SpectrumPredictor, Stream2Served, ::testing::Values(nn::DecoderKind::kRecurrent, nn::DecoderKind::kDirect),
                         [](const auto& info) { return std::string(nn::decoder_name(info.param)); });

TEST(SpectrumPredictorFactory, ShippedModelFitsTheDefaultConfigAndMisfitsAreRefused) {
  config::SpectralServiceConfig c;
  auto p = make_spectrum_predictor(c);
  EXPECT_NE(p->method().find("stream2"), std::string::npos) << p->method();
  c.set_step_s(0.2);
  EXPECT_THROW(make_spectrum_predictor(c), std::runtime_error);
  c.set_step_s(0.1);
  c.set_history_s(0.5);
  EXPECT_THROW(make_spectrum_predictor(c), std::runtime_error) << "too short a history for the model";
  c.set_history_s(3.0);
  c.set_k(5);
  EXPECT_THROW(make_spectrum_predictor(c), std::runtime_error) << "another k than the model's";
  c.set_predictor(config::SpectralServiceConfig::PERSISTENCE);
  EXPECT_EQ(make_spectrum_predictor(c)->method(), "persistence");
}

}  // namespace
}  // namespace roadcast::inference

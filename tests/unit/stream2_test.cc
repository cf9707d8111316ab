#include <gtest/gtest.h>

#include "data/synthetic_scene.h"
#include "data/trajectory_window.h"
#include "gradient_check.h"
#include "learned/scene_embeddings.h"
#include "learned/spectrum_predictor_factory.h"
#include "learned/stream2_spectrum_predictor.h"
#include "learned/stream2_task.h"
#include "learned/trainer.h"
#include "nn/model_file.h"

namespace roadcast::learned {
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
  d.samples = make_stream2_samples(d.windows, {{scene.name, scene_embeddings(scene, config::GraphConfig(), config::SpectrumConfig())}});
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
  EXPECT_THROW(make_stream2_samples(d.windows, {}), std::invalid_argument);
}

TEST(Stream2Model, GradientCheckAndFileRoundTrip) {
  const Data d = synthetic_stream2(1);
  Stream2Model model(4, 8, 6, 0.1, 3, 5);
  std::vector<Stream2Sample> few(d.samples.begin(), d.samples.begin() + 3);
  Stream2Task task(std::move(model), few, few);
  std::vector<std::size_t> batch = {0, 1, 2};
  task.train_loss(batch, false, true);
  for (nn::Parameter* p : task.parameters()) {
    const Eigen::MatrixXd analytic = p->grad;
    EXPECT_LT(nn::worst_relative_error(p->value, analytic, [&] { return task.train_loss(batch, false, false); }), 1e-3) << p->name;
    p->zero_grad();
  }
  model::ModelFile file = task.to_file();
  file.set_model_id("s2");
  const std::string path = ::testing::TempDir() + "/stream2.rcmodel";
  nn::write_model_file(path, file);
  Stream2Task loaded(Stream2Model::from_file(nn::read_model_file(path)), few, few);
  EXPECT_EQ(loaded.validate().loss, task.validate().loss);
  file.mutable_architecture()->set_kind("stream1-lstm-encoder-decoder");
  EXPECT_THROW(Stream2Model::from_file(file), std::runtime_error);
}

TEST(Stream2Task, TrainingLowersTheValidationErrorReproducibly) {
  const Data train = synthetic_stream2(1), validation = synthetic_stream2(2);
  auto run = [&] {
    Stream2Task task(Stream2Model(4, 8, 6, 0.1, 8, 3), train.samples, validation.samples);
    config::TrainingSchedule s;
    s.set_steps(150);
    s.set_warm_up_steps(0);
    s.set_batch_size(32);
    s.set_time_budget_s(0);
    s.set_checkpoint_every_steps(0);
    s.set_validate_every_steps(50);
    const double before = task.validate().loss;
    const TrainingResult r = Trainer(s, task).train(nullptr, nullptr);
    return std::make_pair(before, r.best_validation_score);
  };
  const auto [before, after] = run();
  EXPECT_LT(after, 0.5 * before) << "validation MSE from " << before;
  EXPECT_EQ(run().second, after) << "the same seed trains the same";
  EXPECT_GT(Stream2Task::persistence_squared_error(validation.samples), 0.0);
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
  Stream2SpectrumPredictor p(Stream2Model(4, 20, 30, 0.1, 6, 1), "s2");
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

TEST(SpectrumPredictorFactory, ShippedModelFitsTheDefaultConfigAndMisfitsAreRefused) {
  config::SpectralServiceConfig c;
  auto p = make_spectrum_predictor(c);
  EXPECT_NE(p->method().find("stream2"), std::string::npos) << p->method();
  c.set_step_s(0.2);
  EXPECT_THROW(make_spectrum_predictor(c), std::runtime_error);
  c.set_step_s(0.1);
  c.set_history_s(0.5);
  EXPECT_THROW(make_spectrum_predictor(c), std::runtime_error) << "too short a history for the model";
  c.set_predictor(config::SpectralServiceConfig::PERSISTENCE);
  EXPECT_EQ(make_spectrum_predictor(c)->method(), "persistence");
}

}  // namespace
}  // namespace roadcast::learned

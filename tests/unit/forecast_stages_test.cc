#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <vector>

#include <gtest/gtest.h>

#include "behavior/theta_rule_stage.h"
#include "forecast/constant_velocity_predictor.h"
#include "forecast/spectral_stage.h"
#include "forecast/trajectory_stage.h"

namespace roadcast::forecast {
namespace {

TEST(GaussianSteps, HoldsEachQuantityOfTheStepsAsOneContiguousColumn) {
  const GaussianSteps g = {{1, 2, 3, 4, 0.5}, {10, 20, 30, 40, -0.5}, {100, 200, 300, 400, 0.25}};
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(std::vector<double>(g.column(GaussianSteps::kMeanX), g.column(GaussianSteps::kMeanX) + 3), std::vector<double>({1, 10, 100}));
  EXPECT_EQ(std::vector<double>(g.column(GaussianSteps::kSigmaY), g.column(GaussianSteps::kSigmaY) + 3), std::vector<double>({4, 40, 400}));
  EXPECT_EQ(std::vector<double>(g.column(GaussianSteps::kRho), g.column(GaussianSteps::kRho) + 3), std::vector<double>({0.5, -0.5, 0.25}));
  EXPECT_EQ(g[1].mean_y_m, 20);
  EXPECT_EQ(g.back().sigma_x_m, 300);
  GaussianSteps h(2);
  h.set(1, {5, 6, 7, 8, 0.1});
  EXPECT_EQ(h[0].sigma_x_m, 0) << "new steps are zero";
  EXPECT_EQ(h[1].rho, 0.1);
  EXPECT_EQ(h.column(GaussianSteps::kMeanY)[1], 6);
}

SpectrumObservation observation(std::int64_t stamp_ns, std::uint64_t sequence, double value) {
  SpectrumObservation o;
  o.stamp_ns = stamp_ns;
  o.sequence = sequence;
  o.ids = {7, 9};
  o.embedding = Eigen::MatrixXd::Constant(2, 3, value);
  o.theta_rate = {value, std::numeric_limits<double>::quiet_NaN()};
  return o;
}

TEST(SpectralStage, PersistenceHoldsTheLastSpectrumAndRefusesBadOrder) {
  config::SpectralServiceConfig c;
  c.set_horizon_steps(4);
  c.set_k(3);
  c.mutable_sources()->set_max_sources(1);
  c.set_max_agents(2);
  std::map<core::ServiceEvent, std::uint64_t> events;
  SpectralStage stage(c, std::make_unique<PersistenceSpectrumPredictor>(),
                      [&](core::ServiceEvent e, const std::string&, std::uint64_t n) { events[e] += n; });
  EXPECT_TRUE(stage.process("a", observation(100, 0, 0.5)).output);
  const SpectralStageResult r = stage.process("a", observation(200, 3, 0.7));
  ASSERT_TRUE(r.output);
  EXPECT_EQ(r.missed_frames, 2u);
  ASSERT_EQ(r.output->embedding.size(), 4u);
  EXPECT_EQ(r.output->embedding[3](1, 2), 0.7);
  EXPECT_EQ(r.output->theta_rate[2][0], 0.7);
  EXPECT_EQ(r.output->step_ns, 100'000'000);
  EXPECT_EQ(stage.process("a", observation(200, 4, 0.1)).refused(), core::RejectReason::kStampNotIncreasing);
  SpectrumObservation crowded = observation(300, 5, 0.1);
  crowded.ids.push_back(11);
  EXPECT_EQ(stage.process("a", crowded).refused(), core::RejectReason::kTooManyAgents);
  EXPECT_EQ(stage.process("a", observation(400, 6, 0.1)).missed_frames, 0u) << "refused samples are not missed ones";
  EXPECT_TRUE(stage.process("b", observation(300, 0, 0.1)).output) << "a new source at the cap evicts the least recent";
  EXPECT_EQ(events[core::ServiceEvent::kSourceEvictedLru], 1u);
  EXPECT_EQ(stage.sources(), 1u);
  EXPECT_EQ(stage.predictor().method(), "persistence");
}

// A graph of another k than the graph service's, or one whose forecast would pass
// max_forecast_mb, is refused before its source's state is touched: a 2.6 MB rc/graph of k 64
// became a 77 MB rc/spectrum_forecast under persistence (the embedding once per horizon step).
TEST(SpectralStage, RefusesAnotherKAndAForecastOverItsSizeBound) {
  config::SpectralServiceConfig c;
  c.set_k(3);
  c.set_horizon_steps(30);
  SpectralStage stage(c, std::make_unique<PersistenceSpectrumPredictor>());
  ASSERT_TRUE(stage.process("a", observation(100, 0, 0.5)).output);
  SpectrumObservation wide = observation(200, 1, 0.5);
  wide.embedding = Eigen::MatrixXd::Constant(2, 64, 0.1);
  const SpectralStageResult r = stage.process("a", wide);
  EXPECT_EQ(r.refused(), core::RejectReason::kMalformedSample);
  const std::string& why = r.validation.frame_refusal()->detail;
  EXPECT_NE(why.find("k 64, this service's k 3"), std::string::npos) << why;
  EXPECT_FALSE(r.output);
  EXPECT_EQ(stage.process("a", observation(300, 2, 0.5)).missed_frames, 0u) << "the refused sample is not missed";

  // 2 agents x 30 steps x 4 doubles is 1,920 bytes: a bound of 1 kB refuses it, 2 kB takes it.
  c.set_max_forecast_mb(0.001);
  SpectralStage small(c, std::make_unique<PersistenceSpectrumPredictor>());
  const SpectralStageResult big = small.process("a", observation(100, 0, 0.5));
  EXPECT_EQ(big.refused(), core::RejectReason::kTooManyAgents);
  const std::string& big_why = big.validation.frame_refusal()->detail;
  EXPECT_NE(big_why.find("max_forecast_mb"), std::string::npos) << big_why;
  EXPECT_EQ(small.sources(), 0u) << "a refused first sample makes no source";
  c.set_max_forecast_mb(0.002);
  SpectralStage enough(c, std::make_unique<PersistenceSpectrumPredictor>());
  EXPECT_TRUE(enough.process("a", observation(100, 0, 0.5)).output);
}

TEST(ThetaRuleStage, RefusesOversizedSamplesAndKeepsOrderPerSource) {
  config::BehaviorServiceConfig c;
  c.set_max_agents(1);
  behavior::ThetaRuleStage stage(c);
  EXPECT_EQ(stage.process("a", 100, 0, {1, 2}, {{0.1, 0.1}}).refused(), core::RejectReason::kTooManyAgents);
  EXPECT_EQ(stage.sources(), 0u) << "a refused first sample makes no source";
  EXPECT_FALSE(stage.process("a", 100, 0, {1}, {{0.1}}).refused());
  EXPECT_EQ(stage.process("a", 90, 1, {1}, {{0.1}}).refused(), core::RejectReason::kStampNotIncreasing);
  EXPECT_FALSE(stage.process("a", 200, 2, {1}, {{0.1}}).refused());
}

// A predictor that fails on one frame: the frame is refused as internal_error, its source reset,
// and the stage goes on serving it and the others.
class ThrowingPredictor : public TrajectoryPredictor {
 public:
  std::string method() const override { return "throws-on-frame-3"; }
  std::vector<std::optional<TrajectoryPrediction>> predict(const std::vector<const Track*>& tracks, const TrajectoryRequest& request,
                                                           const NeighbourTracks& neighbours) override {
    if (++calls_ == 3) throw std::runtime_error("injected fault");
    return cv_.predict(tracks, request, neighbours);
  }

 private:
  int calls_ = 0;
  ConstantVelocityPredictor cv_{ConstantVelocityParameters{}};
};

TEST(TrajectoryStage, AFaultInOneFrameResetsItsSourceAndTheStageGoesOn) {
  std::map<core::ServiceEvent, std::uint64_t> events;
  TrajectoryStage stage(config::TrajectoryServiceConfig(), std::make_unique<ThrowingPredictor>(),
                        [&](core::ServiceEvent e, const std::string&, std::uint64_t n) { events[e] += n; });
  auto frame = [](std::int64_t k) {
    core::Frame f;
    f.stamp_ns = k * 100'000'000;
    f.sequence = static_cast<std::uint64_t>(k);
    core::Agent a;
    a.id = 1;
    a.x_m = 2.0 * static_cast<double>(k);
    f.agents.push_back(a);
    return f;
  };
  std::vector<TrajectoryStageResult> results;
  for (std::int64_t k = 0; k < 5; ++k) {
    core::Frame f = frame(k);
    results.push_back(stage.process("s", f));
  }
  EXPECT_TRUE(results[1].output);
  EXPECT_EQ(results[1].output->size(), 1u);
  EXPECT_FALSE(results[2].output);
  ASSERT_EQ(results[2].validation.rejections.size(), 1u);
  EXPECT_EQ(results[2].validation.rejections[0].reason, core::RejectReason::kInternalError);
  EXPECT_EQ(results[2].validation.rejections[0].detail, "injected fault");
  EXPECT_EQ(events[core::ServiceEvent::kSourceResetInternalError], 1u);
  EXPECT_TRUE(results[3].output) << "the source starts afresh";
  EXPECT_TRUE(results[3].output->empty()) << "its track was dropped with it: one sample again";
  EXPECT_EQ(results[4].output->size(), 1u);
}

TEST(ThetaRuleStage, RuleOnTheMeanForecastRate) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto labels = behavior::label_agents({1, 2, 3, 4}, {{0.5, 0.0, nan, 0.03}, {0.3, nan, nan, 0.07}}, behavior::Thresholds{0.2, 0.05});
  ASSERT_EQ(labels.size(), 4u);
  EXPECT_EQ(labels[0].label, behavior::BehaviorLabel::kOverspeeding);
  EXPECT_DOUBLE_EQ(labels[0].theta_rate, 0.4);
  EXPECT_EQ(labels[1].label, behavior::BehaviorLabel::kUnderspeeding) << "undefined steps are skipped";
  EXPECT_EQ(labels[2].label, behavior::BehaviorLabel::kUnknown);
  EXPECT_TRUE(std::isnan(labels[2].theta_rate));
  EXPECT_EQ(labels[3].label, behavior::BehaviorLabel::kNeutral);
}

TEST(TrajectoryStage, ForecastsAgentsOnceTheyHaveEnoughSamples) {
  config::TrajectoryServiceConfig c;
  c.set_horizon_steps(5);
  TrajectoryStage stage(c, std::make_unique<ConstantVelocityPredictor>(ConstantVelocityParameters{}));
  auto frame = [](std::int64_t k, bool with_second) {
    core::Frame f;
    f.stamp_ns = k * 100'000'000;
    f.sequence = static_cast<std::uint64_t>(k);
    core::Agent a;
    a.id = 1;
    a.x_m = 2.0 * k;
    f.agents.push_back(a);
    if (with_second) {
      a.id = 2;
      a.y_m = 1.0 * k;
      f.agents.push_back(a);
    }
    return f;
  };
  core::Frame f0 = frame(0, true), f1 = frame(1, false), f2 = frame(2, true);
  EXPECT_TRUE(stage.process("s", f0).output->empty()) << "one sample is not enough";
  const auto r1 = stage.process("s", f1);
  ASSERT_EQ(r1.output->size(), 1u);
  EXPECT_NEAR((*r1.output)[0].modes.at(0).steps[4].mean_x_m, 2.0 + 20.0 * 0.5, 1e-9) << "20 m/s for 0.5 s";
  const auto r2 = stage.process("s", f2);
  ASSERT_EQ(r2.output->size(), 2u);
  EXPECT_EQ((*r2.output)[1].id, 2u);
  // Agent 2 missed a frame: its velocity comes from the stamps, 2 m over 0.2 s.
  EXPECT_NEAR((*r2.output)[1].modes.at(0).steps[4].mean_y_m, 2.0 + 10.0 * 0.5, 1e-9);
}

// The config's horizon, step and published modes reach the predictor as its request, with each
// track's class from the frame.
class RequestRecorder : public TrajectoryPredictor {
 public:
  RequestRecorder(TrajectoryRequest& seen, std::vector<core::AgentClass>& classes) : seen_(seen), classes_(classes) {}
  std::string method() const override { return "records"; }
  std::vector<std::optional<TrajectoryPrediction>> predict(const std::vector<const Track*>& tracks, const TrajectoryRequest& request,
                                                           const NeighbourTracks&) override {
    seen_ = request;
    classes_.assign(request.classes.begin(), request.classes.end());  // the span outlives no call
    return std::vector<std::optional<TrajectoryPrediction>>(tracks.size());
  }

 private:
  TrajectoryRequest& seen_;
  std::vector<core::AgentClass>& classes_;
};

TEST(TrajectoryStage, AsksThePredictorForTheConfiguredHorizonAndModes) {
  config::TrajectoryServiceConfig c;
  c.set_horizon_steps(12);
  c.set_published_modes(2);
  TrajectoryRequest seen{0, 0, 0};
  std::vector<core::AgentClass> classes;
  TrajectoryStage stage(c, std::make_unique<RequestRecorder>(seen, classes));
  core::Frame f;
  f.agents.push_back(core::Agent{});
  core::Agent walker;
  walker.id = 2;
  walker.x_m = 10.0;
  walker.cls = core::AgentClass::kPedestrian;
  f.agents.push_back(walker);
  stage.process("s", f);
  EXPECT_EQ(seen.step_ns, 100'000'000);
  EXPECT_EQ(seen.steps, 12);
  EXPECT_EQ(seen.modes, 2);
  EXPECT_EQ(classes, (std::vector<core::AgentClass>{core::AgentClass::kCar, core::AgentClass::kPedestrian}));
}

// A writer that creeps its stamps (1 us a frame: nothing is ever old enough to forget by time) and
// sends 1,000 new agent ids each frame: the state stays at the cap, the oldest agents going first.
TEST(TrajectoryStage, TrackedAgentsStayAtTheCapUnderAWriterOfEndlessNewIds) {
  config::TrajectoryServiceConfig c;
  c.mutable_sources()->set_max_tracked_agents(2000);
  std::uint64_t evicted = 0;
  TrajectoryStage stage(c, std::make_unique<ConstantVelocityPredictor>(ConstantVelocityParameters{}),
                        [&](core::ServiceEvent e, const std::string&, std::uint64_t n) {
                          if (e == core::ServiceEvent::kAgentEvicted) evicted += n;
                        });
  for (std::int64_t k = 0; k < 50; ++k) {
    core::Frame f;
    f.stamp_ns = 1000 * k;
    f.sequence = static_cast<std::uint64_t>(k);
    for (int j = 0; j < 1000; ++j) {
      core::Agent a;
      a.id = static_cast<core::AgentId>(k * 1000 + j);
      a.x_m = j;
      f.agents.push_back(a);
    }
    ASSERT_TRUE(stage.process("creep", f).output);
    ASSERT_LE(stage.tracked_agents(), 2000u);
  }
  EXPECT_EQ(evicted, 50u * 1000u - 2000u);
}

// Two workers, each keeping its shard: together they forecast every agent exactly once, with the
// values one unsharded worker gives. Ids are all even, the pattern a plain id % 2 would split badly.
TEST(TrajectoryStage, ShardsSplitTheAgentsExactlyOnce) {
  auto frame = [](std::int64_t k) {
    core::Frame f;
    f.stamp_ns = k * 100'000'000;
    f.sequence = static_cast<std::uint64_t>(k);
    for (core::AgentId id = 0; id < 400; id += 2) {
      core::Agent a;
      a.id = id;
      a.x_m = 1.5 * static_cast<double>(k) * static_cast<double>(id % 7 + 1);
      a.y_m = 4.0 * static_cast<double>(id);
      f.agents.push_back(a);
    }
    return f;
  };
  config::TrajectoryServiceConfig whole_config;
  TrajectoryStage whole(whole_config, std::make_unique<ConstantVelocityPredictor>(ConstantVelocityParameters{}));
  std::vector<std::unique_ptr<TrajectoryStage>> shards;
  for (std::uint32_t i = 0; i < 2; ++i) {
    config::TrajectoryServiceConfig c;
    c.set_shard_count(2);
    c.set_shard_index(i);
    shards.push_back(std::make_unique<TrajectoryStage>(c, std::make_unique<ConstantVelocityPredictor>(ConstantVelocityParameters{})));
  }
  for (std::int64_t k = 0; k < 4; ++k) {
    core::Frame f = frame(k);
    const auto expected = whole.process("s", f);
    std::map<core::AgentId, GaussianSteps> got;
    std::size_t parts = 0;
    for (auto& stage : shards) {
      core::Frame g = frame(k);
      const auto r = stage->process("s", g);
      ASSERT_TRUE(r.output);
      parts += r.output->size();
      for (const auto& a : *r.output) {
        EXPECT_TRUE(got.emplace(a.id, a.modes.at(0).steps).second) << "agent " << a.id << " forecast by both shards";
        EXPECT_TRUE(stage->shard().owns(a.id));
      }
      if (k > 0) {
        EXPECT_GT(r.output->size(), 70u) << "shard " << stage->shard().index() << " holds about half of 200";
        EXPECT_LT(r.output->size(), 130u) << "shard " << stage->shard().index() << " holds about half of 200";
      }
    }
    ASSERT_EQ(parts, expected.output->size()) << "frame " << k;
    for (const auto& a : (*expected.output)) {
      ASSERT_TRUE(got.count(a.id)) << "agent " << a.id << " forecast by neither shard";
      EXPECT_EQ(got.at(a.id).back().mean_x_m, a.modes.at(0).steps.back().mean_x_m);
    }
  }
  config::TrajectoryServiceConfig bad;
  bad.set_shard_count(2);
  bad.set_shard_index(2);
  EXPECT_THROW(TrajectoryStage(bad, std::make_unique<ConstantVelocityPredictor>(ConstantVelocityParameters{})), std::invalid_argument);
}

// A predictor that reads the `count` nearest neighbours within 10 m and records, per agent it
// forecasts (by its last x), the last x of each neighbour it was given.
class NeighbourRecorder : public TrajectoryPredictor {
 public:
  NeighbourRecorder(std::map<double, std::set<double>>& seen, std::vector<double>& asked, std::size_t count = 8)
      : seen_(seen), asked_(asked), reach_count_(count) {}
  std::string method() const override { return "records neighbours"; }
  NeighbourReach neighbour_reach() const override { return {10.0, reach_count_}; }
  std::vector<std::optional<TrajectoryPrediction>> predict(const std::vector<const Track*>& tracks, const TrajectoryRequest&,
                                                           const NeighbourTracks& neighbours) override {
    EXPECT_EQ(neighbours.size(), tracks.size());
    for (std::size_t k = 0; k < tracks.size() && k < neighbours.size(); ++k) {
      asked_.push_back(tracks[k]->back().x_m);
      auto& around = seen_[tracks[k]->back().x_m];
      for (const auto* n : neighbours[k]) around.insert(n->back().x_m);
    }
    return std::vector<std::optional<TrajectoryPrediction>>(tracks.size());
  }

 private:
  std::map<double, std::set<double>>& seen_;
  std::vector<double>& asked_;
  std::size_t reach_count_;
};

// A predictor that reads neighbours gets, for each agent, the tracks of every agent closer than its
// radius, this worker's or another's: sharding splits the forecasts, not the graph.
TEST(TrajectoryStage, GivesEachAgentItsNeighboursAcrossShards) {
  core::Frame f;
  for (core::AgentId id = 0; id < 20; ++id) {
    core::Agent a;
    a.id = 2 * id;
    a.x_m = 4.0 * static_cast<double>(id);  // 4 m apart: within 10 m of the two on either side
    f.agents.push_back(a);
  }
  std::map<double, std::set<double>> seen;
  std::size_t forecast = 0;
  for (std::uint32_t i = 0; i < 2; ++i) {
    config::TrajectoryServiceConfig c;
    c.set_shard_count(2);
    c.set_shard_index(i);
    std::vector<double> asked;
    TrajectoryStage stage(c, std::make_unique<NeighbourRecorder>(seen, asked));
    core::Frame g = f;
    ASSERT_TRUE(stage.process("s", g).output);
    forecast += asked.size();
    for (const double x : asked) EXPECT_TRUE(stage.shard().owns(static_cast<core::AgentId>(x / 2.0))) << "only its own agents are forecast";
    EXPECT_EQ(stage.tracked_agents(), 20u) << "every agent's track kept, for the neighbours";
  }
  EXPECT_EQ(forecast, 20u);
  ASSERT_EQ(seen.size(), 20u);
  for (const auto& [x, around] : seen) {
    std::set<double> expected;
    for (const double d : {-8.0, -4.0, 4.0, 8.0}) {
      if (x + d >= 0.0 && x + d <= 76.0) expected.insert(x + d);
    }
    EXPECT_EQ(around, expected) << "agent at x " << x;
  }
  // Reading 2, each agent gets its 2 nearest (the two 4 m away, inside the road).
  seen.clear();
  std::vector<double> asked;
  TrajectoryStage nearest(config::TrajectoryServiceConfig(), std::make_unique<NeighbourRecorder>(seen, asked, 2));
  core::Frame g = f;
  ASSERT_TRUE(nearest.process("s", g).output);
  EXPECT_EQ(seen.at(40.0), (std::set<double>{36.0, 44.0}));
  EXPECT_EQ(seen.at(0.0), (std::set<double>{4.0, 8.0}));
}

// However crowded a frame, each agent is given at most the neighbours the predictor reads: 2,000
// agents within a metre are 2 million pairs, but 2,000 lists of 4.
TEST(TrajectoryStage, NeighbourListsStayWithinTheReachInACrowd) {
  core::Frame f;
  for (core::AgentId id = 0; id < 2000; ++id) {
    core::Agent a;
    a.id = id;
    a.x_m = 0.0005 * static_cast<double>(id);
    f.agents.push_back(a);
  }
  std::map<double, std::set<double>> seen;
  std::vector<double> asked;
  TrajectoryStage stage(config::TrajectoryServiceConfig(), std::make_unique<NeighbourRecorder>(seen, asked, 4));
  ASSERT_TRUE(stage.process("s", f).output);
  ASSERT_EQ(asked.size(), 2000u);
  for (const auto& [x, around] : seen) EXPECT_EQ(around.size(), 4u) << "agent at x " << x;
}

}  // namespace
}  // namespace roadcast::forecast

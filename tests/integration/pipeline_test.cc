// The four services as separate processes, fed over DDS; their forecasts must equal what the
// lib/ stages compute in process on the same frames.
#include <fstream>
#include <map>
#include <mutex>
#include <set>

#include <csignal>
#include <filesystem>

#include <unistd.h>

#include <gtest/gtest.h>

#include "behavior/theta_rule_stage.h"
#include "data/synthetic_scene.h"
#include "data/trajectory_window.h"
#include "dds/participant.h"
#include "forecast/spectral_stage.h"
#include "forecast/trajectory_stage.h"
#include "graph/graph_stage.h"
#include "inference/behavior_model_loading.h"
#include "inference/learned_behavior_stage.h"
#include "inference/spectrum_predictor_factory.h"
#include "inference/stream1_model.h"
#include "inference/trajectory_predictor_factory.h"
#include "nn/model_file.h"
#include "roadcast_dds/roadcastPubSubTypes.h"
#include "runtime/text_proto.h"
#include "security/keystore.h"
#include "steps/agent_frame_conversion.h"
#include "steps/graph_conversion.h"
#include "steps/spectrum_conversion.h"
#include "train/stream1_sample.h"
#include "util/child_process.h"

namespace roadcast {
namespace {

using util::ChildProcess;
using namespace std::chrono_literals;

// Samples of `source` (and of `method`, when given) by sequence number, until `count` arrived or
// the timeout.
template <typename T, typename PST>
std::map<std::uint64_t, T> collect(dds::Reader<T, PST>& reader, const std::string& source, std::size_t count,
                                   std::chrono::milliseconds timeout, const std::string& method = "") {
  std::map<std::uint64_t, T> out;
  const auto end = std::chrono::steady_clock::now() + timeout;
  T s;
  while (out.size() < count && std::chrono::steady_clock::now() < end) {
    reader.wait(50ms);
    while (reader.take(s)) {
      if (s.source_id() == source && (method.empty() || s.method() == method)) out[s.sequence_number()] = s;
    }
  }
  return out;
}

// The tests below send frames faster than real time and check every one against the library: a
// queue deeper than the default (8 per source) keeps a stall of this shared 2-core machine from
// letting frames go. A config file of that, plus `extra`.
std::string deep_queue_config(const std::string& name, const std::string& extra = "") {
  const std::string path = ::testing::TempDir() + "/" + name + ".pbtxt";
  std::ofstream(path) << "sources { max_pending_per_source: 256 }\n" << extra;
  return path;
}

// roadcast-<name> on `domain`, with a config file when one is given, secured as itself when a
// keystore is.
std::unique_ptr<ChildProcess> start_service(const std::string& name, int domain, const std::string& config = "",
                                            const std::string& keystore = "") {
  std::vector<std::string> args = {"--domain", std::to_string(domain)};
  if (!config.empty()) args.insert(args.end(), {"--config", config});
  if (!keystore.empty()) args.insert(args.end(), {"--keystore", keystore});
  return std::make_unique<ChildProcess>(ROADCAST_SERVICE_DIR "/roadcast-" + name, args);
}

// Sends one-agent frames of a "probe" source until an output of it (by `method`, when given)
// arrives on `output`: the services have matched each other all the way down.
template <typename T, typename PST>
bool probe_comes_through(dds::Writer<::roadcast_msgs::msg::AgentFrame, ::roadcast_msgs::msg::AgentFramePubSubType>& writer,
                         dds::Reader<T, PST>& output, const std::string& method = "") {
  core::Frame probe;
  probe.agents.resize(1);
  for (std::uint64_t k = 0; k < 600; ++k) {
    probe.stamp_ns = static_cast<std::int64_t>(k + 1) * 1'000'000;
    probe.sequence = k;
    ::roadcast_msgs::msg::AgentFrame s = steps::to_agent_frame("probe", probe);
    writer.write(s);
    if (!collect(output, "probe", 1, 50ms, method).empty()) return true;
  }
  return false;
}

// The whole pipeline on `domain`, secured with `keystore` when one is given (this test then runs
// as its identity "pipeline-test"): every forecast equal to what the library computes.
void four_services_forecast_every_agent_as_the_library_does(int domain, const std::string& keystore) {
  // A 1 s theta' window, so that behavior labels are defined within this short scene.
  const std::string graph_config_path = ::testing::TempDir() + "/pipeline_graph.pbtxt";
  std::ofstream(graph_config_path) << "degree { window_s: 1.0 }\nsources { max_pending_per_source: 256 }\n";
  config::GraphServiceConfig graph_config;
  runtime::load_text_proto(graph_config_path, graph_config);

  // Two behavior services: the learned classifier (the default) on rc/agents and the rule on
  // rc/spectrum_forecast, both publishing rc/behavior, told apart by their method.
  std::vector<std::unique_ptr<ChildProcess>> services;
  services.push_back(start_service("graph", domain, graph_config_path, keystore));
  for (const char* s : {"trajectory", "spectral", "behavior"}) services.push_back(start_service(s, domain, deep_queue_config(s), keystore));
  services.push_back(start_service("behavior", domain, deep_queue_config("behavior-rule", "method: THETA_RULE\n"), keystore));
  dds::DdsParticipant p(domain, keystore.empty() ? ROADCAST_DEFAULT_DDS_PROFILE : ROADCAST_SECURE_DDS_PROFILE, {keystore, "pipeline-test"});
  dds::Writer<::roadcast_msgs::msg::AgentFrame, ::roadcast_msgs::msg::AgentFramePubSubType> writer(p, core::kAgentsTopic);
  dds::Reader<::roadcast_msgs::msg::TrajectoryForecast, ::roadcast_msgs::msg::TrajectoryForecastPubSubType> trajectories(
      p, core::kTrajectoryForecastTopic);
  // Each behavior reader hears both services (2 x 25 frames) while the test reads the others:
  // deeper than the default 32.
  using BehaviorReader = dds::Reader<::roadcast_msgs::msg::BehaviorForecast, ::roadcast_msgs::msg::BehaviorForecastPubSubType>;
  auto deep = p.reader_qos(core::kBehaviorTopic);
  deep.history().depth = 256;
  BehaviorReader rule_behaviors(p, core::kBehaviorTopic, deep);
  BehaviorReader learned_behaviors(p, core::kBehaviorTopic, deep);
  config::BehaviorServiceConfig bc;
  const std::string rule_method = behavior::behavior_method(bc.behavior());
  const inference::LoadedBehaviorModel behavior_model = inference::load_behavior_model(bc);
  ASSERT_TRUE(dds::wait_for_matched(writer, 3, 30s)) << "graph, trajectory and the learned behavior service subscribe to rc/agents";
  ASSERT_TRUE(dds::wait_for_matched(trajectories, 1, 30s));
  ASSERT_TRUE(dds::wait_for_matched(rule_behaviors, 2, 30s));
  ASSERT_TRUE(dds::wait_for_matched(learned_behaviors, 2, 30s));
  // The services must also have matched each other: a probe source must come all the way through
  // to rc/behavior before the scene is sent.
  ASSERT_TRUE(probe_comes_through(writer, rule_behaviors, rule_method)) << "the chain graph -> spectral -> behavior never connected";
  ASSERT_TRUE(probe_comes_through(writer, learned_behaviors, behavior_model.model_id));

  config::SyntheticConfig sc;
  sc.set_agents(40);
  sc.set_duration_s(2.5);
  sc.set_warmup_s(5);
  sc.set_density_per_km_lane(40);
  const core::Scene scene = data::generate_synthetic_scene(sc).scene;
  for (const core::Frame& f : scene.frames) {
    ::roadcast_msgs::msg::AgentFrame s = steps::to_agent_frame("pipe", f);
    ASSERT_TRUE(writer.write(s));
    std::this_thread::sleep_for(3ms);
  }
  const std::size_t n = scene.frames.size();
  const auto traj = collect(trajectories, "pipe", n, 30s);
  const auto beh = collect(rule_behaviors, "pipe", n, 30s, rule_method);
  const auto learned_beh = collect(learned_behaviors, "pipe", n, 30s, behavior_model.model_id);
  ASSERT_EQ(traj.size(), n);
  ASSERT_EQ(beh.size(), n);
  ASSERT_EQ(learned_beh.size(), n);

  // The same frames through the lib/ stages, in process.
  graph::GraphStage graph_stage(graph_config);
  config::TrajectoryServiceConfig tc;
  forecast::TrajectoryStage trajectory_stage(tc, inference::make_trajectory_predictor(tc));
  ASSERT_EQ(trajectory_stage.predictor().method().rfind("stream1-synthetic", 0), 0u);
  config::SpectralServiceConfig spc;
  forecast::SpectralStage spectral_stage(spc, inference::make_spectrum_predictor(spc));
  const behavior::Thresholds thresholds{bc.behavior().lambda1(), bc.behavior().lambda2()};
  inference::LearnedBehaviorStage learned_stage(bc, behavior_model.model, behavior_model.model_id);
  std::map<core::AgentId, int> seen;
  std::size_t labelled = 0, by_model = 0, learned_labelled = 0;
  for (std::size_t i = 0; i < n; ++i) {
    core::Frame f = scene.frames[i];
    for (const auto& a : f.agents) ++seen[a.id];
    const auto& t = traj.at(f.sequence);
    EXPECT_EQ(t.stamp_ns(), f.stamp_ns);
    EXPECT_EQ(t.method(), trajectory_stage.predictor().method()) << "the shipped stream 1 model, baseline for short tracks";
    const auto expected_t = trajectory_stage.process("pipe", f);
    ASSERT_TRUE(expected_t.output);
    const std::vector<forecast::AgentForecast>& expected_forecasts = *expected_t.output;
    ASSERT_EQ(t.agents().size(), expected_forecasts.size());
    std::size_t old_enough = 0;
    for (const auto& [id, count] : seen) old_enough += count >= 2;
    EXPECT_EQ(t.agents().size(), i == 0 ? 0u : old_enough) << "every agent seen twice is forecast";
    for (std::size_t a = 0; a < t.agents().size(); ++a) {
      EXPECT_EQ(t.agents()[a].agent_id(), expected_forecasts[a].id);
      EXPECT_EQ(t.agents()[a].method(), expected_forecasts[a].method);
      by_model += t.agents()[a].method().rfind("stream1-synthetic", 0) == 0;
      ASSERT_EQ(t.agents()[a].modes().size(), expected_forecasts[a].modes.size());
      for (std::size_t m = 0; m < expected_forecasts[a].modes.size(); ++m) {
        const auto& got = t.agents()[a].modes()[m];
        const auto& want = expected_forecasts[a].modes[m];
        EXPECT_EQ(got.probability(), want.probability);
        ASSERT_EQ(got.mean_x_m().size(), want.steps.size());
        for (std::size_t s = 0; s < want.steps.size(); ++s) {
          const forecast::GaussianStep& g = want.steps[s];
          EXPECT_EQ(std::vector<double>({got.mean_x_m()[s], got.mean_y_m().at(s)}), std::vector<double>({g.mean_x_m, g.mean_y_m}))
              << "agent " << expected_forecasts[a].id << " mode " << m << " step " << s;
          EXPECT_EQ(std::vector<float>({got.sigma_x_m().at(s), got.sigma_y_m().at(s), got.rho().at(s)}),
                    std::vector<float>({static_cast<float>(g.sigma_x_m), static_cast<float>(g.sigma_y_m), static_cast<float>(g.rho)}))
              << "agent " << expected_forecasts[a].id << " mode " << m << " step " << s;
        }
      }
    }

    core::Frame g = scene.frames[i];
    const auto gr = graph_stage.process("pipe", g);
    ASSERT_TRUE(gr.output);
    auto obs = steps::to_spectrum_observation(steps::to_graph_message("pipe", g, gr.output->frame, *gr.output->degrees), spc.variant());
    ASSERT_TRUE(obs) << obs.error();
    const auto sr = spectral_stage.process("pipe", std::move(*obs));
    ASSERT_TRUE(sr.output);
    const auto sm = steps::to_spectrum_forecast_message("pipe", "persistence", *sr.output);
    const auto labels = behavior::label_agents(sm.agent_ids(), steps::forecast_theta_rates(sm).value(), thresholds);
    const auto& b = beh.at(g.sequence);
    EXPECT_EQ(b.stamp_ns(), g.stamp_ns);
    ASSERT_EQ(b.agents().size(), labels.size()) << "every agent gets a label";
    for (std::size_t a = 0; a < labels.size(); ++a) {
      EXPECT_EQ(b.agents()[a].agent_id(), labels[a].agent_id);
      EXPECT_EQ(static_cast<int>(b.agents()[a].label()), static_cast<int>(labels[a].label));
      labelled += labels[a].label != behavior::BehaviorLabel::kUnknown;
    }

    core::Frame l = scene.frames[i];
    const auto lr = learned_stage.process("pipe", l);
    ASSERT_TRUE(lr.output);
    const std::vector<behavior::AgentLabel>& learned_labels = *lr.output;
    const auto& lb = learned_beh.at(l.sequence);
    EXPECT_EQ(lb.stamp_ns(), l.stamp_ns);
    ASSERT_EQ(lb.agents().size(), learned_labels.size()) << "every agent gets a label";
    for (std::size_t a = 0; a < learned_labels.size(); ++a) {
      EXPECT_EQ(lb.agents()[a].agent_id(), learned_labels[a].agent_id);
      EXPECT_EQ(static_cast<int>(lb.agents()[a].label()), static_cast<int>(learned_labels[a].label));
      learned_labelled += learned_labels[a].label != behavior::BehaviorLabel::kUnknown;
    }
  }
  EXPECT_GT(labelled, 0u) << "after the 1 s window, agents carry real labels";
  EXPECT_GT(learned_labelled, 0u) << "after the classifier's 1.9 s window, too";
  EXPECT_GT(by_model, 0u) << "agents seen for 2 s are forecast by the model, not only the baseline";

  for (auto& s : services) s->signal(SIGTERM);
  const auto start = std::chrono::steady_clock::now();
  for (auto& s : services) EXPECT_EQ(s->wait(2s), 0);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 2s) << "all five stop within 2 s";
}

TEST(Pipeline, FourServicesForecastEveryAgentAsTheLibraryDoes) { four_services_forecast_every_agent_as_the_library_does(70, ""); }

// Under DDS Security every forecast is the library's too, so the same as the unsecured pipeline's.
TEST(Pipeline, SecuredFourServicesForecastEveryAgentAsTheLibraryDoes) {
  const std::filesystem::path keystore = ::testing::TempDir() + "/pipeline-keystore-" + std::to_string(::getpid());
  std::filesystem::remove_all(keystore);
  const security::KeystoreOptions options;
  security::create_keystore(keystore, options);
  security::add_identity(keystore, {"pipeline-test", {core::kAgentsTopic}, {core::kTrajectoryForecastTopic, core::kBehaviorTopic}},
                         options);
  four_services_forecast_every_agent_as_the_library_does(90, keystore.string());
  std::filesystem::remove_all(keystore);
}

// Two trajectory workers sharded by agent id and one unsharded, all on rc/trajectory_forecast:
// for every frame the two parts hold every agent the unsharded worker forecast, each exactly once.
// The traffic the sharded workers are fed.
core::Scene sharded_scene() {
  config::SyntheticConfig sc;
  sc.set_agents(60);
  sc.set_duration_s(3);
  sc.set_warmup_s(5);
  return data::generate_synthetic_scene(sc).scene;
}

// Two workers, each forecasting its shard of the agents, and one forecasting them all, on
// `domain`, with `extra` in each one's config: the shards forecast every agent exactly once, as
// the whole one does (its forecasts, by sequence number, into `whole_out` when given).
void sharded_workers_forecast_as_one(int domain, const std::string& extra,
                                     std::map<std::uint64_t, ::roadcast_msgs::msg::TrajectoryForecast>* whole_out = nullptr) {
  std::vector<std::unique_ptr<ChildProcess>> workers;
  for (int k = 0; k < 2; ++k) {
    const std::string name = "shard" + std::to_string(domain) + "-" + std::to_string(k);
    workers.push_back(
        start_service("trajectory", domain, deep_queue_config(name, extra + "shard_count: 2\nshard_index: " + std::to_string(k) + "\n")));
  }
  workers.push_back(start_service("trajectory", domain, deep_queue_config("whole" + std::to_string(domain), extra)));
  // Per frame: the unsharded forecast, and each shard's part, taken on arrival (the three writers
  // share the reader's history of 32); declared before the reader, so they outlive its callbacks.
  std::map<std::uint64_t, ::roadcast_msgs::msg::TrajectoryForecast> whole;
  std::map<std::uint64_t, std::map<std::uint32_t, ::roadcast_msgs::msg::TrajectoryForecast>> parts;
  std::size_t twice = 0;
  std::mutex mutex;
  dds::DdsParticipant p(domain, ROADCAST_DEFAULT_DDS_PROFILE);
  dds::Writer<::roadcast_msgs::msg::AgentFrame, ::roadcast_msgs::msg::AgentFramePubSubType> writer(p, core::kAgentsTopic);
  dds::Reader<::roadcast_msgs::msg::TrajectoryForecast, ::roadcast_msgs::msg::TrajectoryForecastPubSubType> reader(
      p, core::kTrajectoryForecastTopic);
  ASSERT_TRUE(dds::wait_for_matched(writer, 3, 30s));
  ASSERT_TRUE(dds::wait_for_matched(reader, 3, 30s));
  // Each worker must also have matched this writer: probe frames until all three answer.
  {
    core::Frame probe;
    probe.agents.resize(1);
    std::set<std::pair<std::uint32_t, std::uint32_t>> answered;  // (shard_count, shard_index)
    ::roadcast_msgs::msg::TrajectoryForecast f;
    // By the clock, not by count: the matched workers answer within a millisecond, so a count
    // of probes can run out before the last worker has matched.
    const auto deadline = std::chrono::steady_clock::now() + 30s;
    for (std::uint64_t k = 0; std::chrono::steady_clock::now() < deadline && answered.size() < 3; ++k) {
      probe.stamp_ns = static_cast<std::int64_t>(k + 1) * 1'000'000;
      probe.sequence = k;
      ::roadcast_msgs::msg::AgentFrame s = steps::to_agent_frame("probe", probe);
      writer.write(s);
      reader.wait(50ms);
      while (reader.take(f)) answered.insert({f.shard_count(), f.shard_index()});
    }
    ASSERT_EQ(answered.size(), 3u) << "not every worker connected";
  }

  const core::Scene scene = sharded_scene();
  reader.on_data([&] {
    ::roadcast_msgs::msg::TrajectoryForecast s;
    while (reader.take(s)) {
      if (s.source_id() != "shards") continue;
      std::lock_guard lock(mutex);
      if (s.shard_count() == 1) {
        whole[s.sequence_number()] = s;
      } else {
        twice += !parts[s.sequence_number()].emplace(s.shard_index(), s).second;
      }
    }
  });
  for (const core::Frame& f : scene.frames) {
    ::roadcast_msgs::msg::AgentFrame a = steps::to_agent_frame("shards", f);
    ASSERT_TRUE(writer.write(a));
    std::this_thread::sleep_for(10ms);
  }
  const std::size_t n = scene.frames.size();
  const auto end = std::chrono::steady_clock::now() + 30s;
  auto complete = [&] {
    if (whole.size() < n || parts.size() < n) return false;
    for (const auto& [seq, by_shard] : parts) {
      if (by_shard.size() < 2) return false;
    }
    return true;
  };
  while (std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(50ms);
    std::lock_guard lock(mutex);
    if (complete()) break;
  }
  std::lock_guard lock(mutex);
  EXPECT_EQ(twice, 0u) << "a shard's part arrived twice";
  for (const auto& [seq, by_shard] : parts) {
    for (const auto& [shard, part] : by_shard) EXPECT_EQ(part.shard_count(), 2u);
  }
  ASSERT_TRUE(complete()) << whole.size() << " whole and " << parts.size() << " sharded frames of " << n;
  std::size_t forecasts = 0;
  for (const auto& [seq, w] : whole) {
    std::map<std::uint64_t, const ::roadcast_msgs::msg::AgentTrajectory*> from_shards;
    for (const auto& [shard, part] : parts.at(seq)) {
      for (const auto& a : part.agents()) {
        EXPECT_TRUE(from_shards.emplace(a.agent_id(), &a).second) << "agent " << a.agent_id() << " forecast twice in frame " << seq;
      }
    }
    ASSERT_EQ(from_shards.size(), w.agents().size()) << "frame " << seq;
    for (const auto& a : w.agents()) {
      const auto it = from_shards.find(a.agent_id());
      ASSERT_NE(it, from_shards.end()) << "agent " << a.agent_id() << " not forecast by either shard in frame " << seq;
      // The same model on another batch: equal to float rounding.
      EXPECT_NEAR(it->second->modes().at(0).mean_x_m().back(), a.modes().at(0).mean_x_m().back(), 1e-3);
      ++forecasts;
    }
  }
  EXPECT_GT(forecasts, 40u * n) << "most of the 60 agents in most frames";
  for (auto& w : workers) w->signal(SIGTERM);
  for (auto& w : workers) EXPECT_EQ(w->wait(3s), 0);
  if (whole_out != nullptr) *whole_out = whole;
}

TEST(Pipeline, TwoShardedTrajectoryWorkersForecastEveryAgentExactlyOnce) { sharded_workers_forecast_as_one(75, ""); }

// A predictor without the neighbours its model reads: what a worker that kept only its own
// agents would forecast.
class WithoutNeighbours : public forecast::TrajectoryPredictor {
 public:
  explicit WithoutNeighbours(std::unique_ptr<forecast::TrajectoryPredictor> p) : p_(std::move(p)) {}
  std::string method() const override { return p_->method(); }
  std::vector<std::optional<forecast::TrajectoryPrediction>> predict(const std::vector<const forecast::Track*>& tracks,
                                                                     const forecast::TrajectoryRequest& request,
                                                                     const forecast::NeighbourTracks&) override {
    return p_->predict(tracks, request, {});
  }

 private:
  std::unique_ptr<forecast::TrajectoryPredictor> p_;
};

// With a model that reads each agent's neighbours, a worker's agents still see all of theirs,
// the other worker's too: the shards forecast what one worker does, and that is what the library's
// stage forecasts with the neighbours, not without. The model is untrained but normalized on
// this traffic, so its forecasts move with the neighbours it is given.
TEST(Pipeline, ShardedWorkersWithGraphContextForecastAsOne) {
  config::SyntheticConfig sc;
  sc.set_agents(60);
  sc.set_duration_s(8);  // windows of 5 s
  sc.set_warmup_s(5);
  sc.set_seed(7);
  inference::Stream1Geometry g{20, 30, 0.1, 5, 5, true, 3};
  g.neighbours = 4;
  g.neighbour_radius_m = 30.0;
  const auto windows = data::make_windows(data::generate_synthetic_scene(sc).scene, {20, 30, 5, g.neighbour_radius_m});
  inference::Stream1Model model(g, {16, 6, nn::DecoderKind::kDirect}, 3);
  model.set_normalization(train::fit_normalization(train::make_stream1_samples(windows, g), model.geometry()));
  model::ModelFile file = model.to_file();
  file.set_model_id("stream1-context-untrained");
  const std::string path = ::testing::TempDir() + "/stream1-context.rcmodel";
  nn::write_model_file(path, file);
  const std::string extra = "model_path: \"" + path + "\"\n";
  std::map<std::uint64_t, ::roadcast_msgs::msg::TrajectoryForecast> served;
  sharded_workers_forecast_as_one(76, extra, &served);

  config::TrajectoryServiceConfig c;
  c.set_model_path(path);
  forecast::TrajectoryStage with(c, inference::make_trajectory_predictor(c));
  forecast::TrajectoryStage without(c, std::make_unique<WithoutNeighbours>(inference::make_trajectory_predictor(c)));
  std::size_t compared = 0, moved = 0;
  for (const core::Frame& recorded : sharded_scene().frames) {
    core::Frame f = recorded, g = recorded;
    const auto r = with.process("shards", f);
    const auto alone = without.process("shards", g);
    ASSERT_TRUE(r.output && alone.output) << "frame " << f.sequence;
    ASSERT_TRUE(served.count(f.sequence)) << "frame " << f.sequence;
    const auto& out = served.at(f.sequence).agents();
    ASSERT_EQ(out.size(), r.output->size()) << "frame " << f.sequence;
    ASSERT_EQ(alone.output->size(), r.output->size());
    for (std::size_t k = 0; k < out.size(); ++k) {
      ASSERT_EQ(out[k].agent_id(), (*r.output)[k].id);
      const double x = out[k].modes().at(0).mean_x_m().back();
      EXPECT_NEAR(x, (*r.output)[k].modes.at(0).steps.back().mean_x_m, 1e-3) << "agent " << out[k].agent_id();
      ++compared;
      if (std::abs(x - (*alone.output)[k].modes.at(0).steps.back().mean_x_m) > 1e-2) ++moved;
    }
  }
  EXPECT_GT(compared, 1000u);
  EXPECT_GT(moved, compared / 4) << "the neighbours move the forecasts";
}

// Sources at 5, 10 and 20 Hz (the models' step is 0.1 s): every agent seen for the models' 2 s is
// forecast by the models themselves, each agent's forecast naming its method; a service that fell
// back to its baseline for a whole source (as it did at any rate but 10 Hz) fails this.
TEST(Pipeline, SourcesAtAnyRateGetTheLearnedForecasts) {
  const int domain = 73;
  std::vector<std::unique_ptr<ChildProcess>> services;
  for (const char* s : {"graph", "trajectory", "spectral"}) services.push_back(start_service(s, domain));
  dds::DdsParticipant p(domain, ROADCAST_DEFAULT_DDS_PROFILE);
  dds::Writer<::roadcast_msgs::msg::AgentFrame, ::roadcast_msgs::msg::AgentFramePubSubType> writer(p, core::kAgentsTopic);
  dds::Reader<::roadcast_msgs::msg::TrajectoryForecast, ::roadcast_msgs::msg::TrajectoryForecastPubSubType> trajectories(
      p, core::kTrajectoryForecastTopic);
  dds::Reader<::roadcast_msgs::msg::SpectrumForecast, ::roadcast_msgs::msg::SpectrumForecastPubSubType> spectra(
      p, core::kSpectrumForecastTopic);
  ASSERT_TRUE(dds::wait_for_matched(writer, 2, 30s));
  ASSERT_TRUE(dds::wait_for_matched(trajectories, 1, 30s));
  ASSERT_TRUE(dds::wait_for_matched(spectra, 1, 30s));
  ASSERT_TRUE(probe_comes_through(writer, spectra)) << "the chain graph -> spectral never connected";
  for (const double rate_hz : {5.0, 10.0, 20.0}) {
    config::SyntheticConfig sc;
    sc.set_agents(30);
    sc.set_duration_s(3.0);
    sc.set_warmup_s(5);
    sc.set_step_s(1.0 / rate_hz);
    sc.set_density_per_km_lane(40);
    const core::Scene scene = data::generate_synthetic_scene(sc).scene;
    const std::string source = "rate-" + std::to_string(static_cast<int>(rate_hz));
    std::map<std::uint64_t, ::roadcast_msgs::msg::TrajectoryForecast> t;
    std::map<std::uint64_t, ::roadcast_msgs::msg::SpectrumForecast> g;
    auto take = [&](std::chrono::milliseconds wait) {
      for (auto& [seq, f] : collect(trajectories, source, 1000, wait)) t[seq] = f;
      for (auto& [seq, f] : collect(spectra, source, 1000, wait)) g[seq] = f;
    };
    for (const core::Frame& f : scene.frames) {
      ::roadcast_msgs::msg::AgentFrame a = steps::to_agent_frame(source, f);
      ASSERT_TRUE(writer.write(a));
      take(5ms);  // while sending: the readers keep the last 32 only
    }
    const std::uint64_t last = scene.frames.back().sequence;
    for (int i = 0; i < 100 && !(t.count(last) && g.count(last)); ++i) take(50ms);
    // The last frame's forecasts: every agent has been seen for the whole 3 s.
    ASSERT_TRUE(t.count(last) && g.count(last))
        << source << ": " << t.size() << " and " << g.size() << " of " << scene.frames.size() << " frames forecast";
    std::size_t learned_trajectories = 0, learned_spectra = 0;
    for (const auto& a : t.at(last).agents()) learned_trajectories += a.method().rfind("stream1", 0) == 0;
    for (const auto& m : g.at(last).agent_method()) learned_spectra += m.rfind("stream2", 0) == 0;
    EXPECT_EQ(learned_trajectories, t.at(last).agents().size()) << source << ": every agent forecast by the stream 1 model";
    EXPECT_EQ(t.at(last).agents().size(), scene.frames.back().agents.size()) << source;
    EXPECT_EQ(learned_spectra, g.at(last).agent_ids().size()) << source << ": every agent forecast by the stream 2 model";
    // The first frames cannot be: too short a history. Their forecasts say so.
    const auto& early = t.begin()->second;
    for (const auto& a : early.agents()) EXPECT_EQ(a.method().rfind("constant-velocity", 0), 0u) << source;
  }
  for (auto& s : services) s->signal(SIGTERM);
  for (auto& s : services) EXPECT_EQ(s->wait(3s), 0);
}

// A value out of range in any service's config stops it at start, before it joins the domain,
// with exit code 78 (EX_CONFIG: the systemd units do not restart on it) and a message naming the
// file, the field, its value and the allowed range.
TEST(Pipeline, EveryServiceRefusesAnInvalidConfigBeforeJoiningTheDomain) {
  const int domain = 74;
  dds::DdsParticipant p(domain, ROADCAST_DEFAULT_DDS_PROFILE);
  dds::Reader<::roadcast_msgs::msg::ServiceStatus, ::roadcast_msgs::msg::ServiceStatusPubSubType> status(p, core::kStatusTopic);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"graph", "graph { mu_m: -1 }"},
      {"graph", "spectrum { k: 0 }"},
      {"graph", "degree { window_s: 0 }"},
      {"trajectory", "horizon_steps: -3"},
      {"trajectory", "shard_count: 2 shard_index: 2"},
      {"spectral", "status_period_s: 0"},
      {"behavior", "behavior { lambda1: 0.01 lambda2: 0.05 }"},
      {"behavior", "sources { idle_timeout_s: nan }"},
  };
  const std::vector<std::string> expected = {"graph.mu_m = -1: allowed (0, 1000]",
                                             "spectrum.k = 0: allowed [1, 64]",
                                             "degree.window_s = 0: allowed (0, 3600]",
                                             "horizon_steps = -3: allowed [1, 1000]",
                                             "shard_index = 2: allowed < shard_count (2)",
                                             "status_period_s = 0: allowed [0.01, 3600]",
                                             "behavior.lambda2 = 0.05: allowed <= lambda1 (0.01)",
                                             "sources.idle_timeout_s = nan: allowed finite"};
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const auto& [service, text] = cases[i];
    const std::string config = ::testing::TempDir() + "/bad" + std::to_string(i) + ".pbtxt";
    const std::string log = ::testing::TempDir() + "/bad" + std::to_string(i) + ".log";
    std::ofstream(config) << text << "\n";
    ChildProcess child(ROADCAST_SERVICE_DIR "/roadcast-" + service, {"--domain", std::to_string(domain), "--config", config}, log, true);
    EXPECT_EQ(child.wait(10s), 78) << service << ": " << text;
    std::ifstream in(log);
    const std::string out((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(out.find(config), std::string::npos) << out;
    EXPECT_NE(out.find(expected[i]), std::string::npos) << out;
  }
  ::roadcast_msgs::msg::ServiceStatus s;
  EXPECT_FALSE(status.take(s)) << "no service published a status: none joined the domain";
  EXPECT_EQ(status.matched(), 0);
}

}  // namespace
}  // namespace roadcast

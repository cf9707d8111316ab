// The four services as separate processes, fed over DDS; their forecasts must equal what the
// lib/ stages compute in process on the same frames.
#include <fstream>
#include <map>

#include <gtest/gtest.h>

#include "behavior/behavior_stage.h"
#include "child_process.h"
#include "core/text_proto.h"
#include "data/synthetic_scene.h"
#include "dds/agent_frame_conversion.h"
#include "dds/forecast_conversion.h"
#include "dds/graph_conversion.h"
#include "dds/participant.h"
#include "dds/topics.h"
#include "forecast/spectral_stage.h"
#include "forecast/trajectory_stage.h"
#include "learned/spectrum_predictor_factory.h"
#include "learned/trajectory_predictor_factory.h"
#include "graph/graph_stage.h"
#include "roadcast_dds/roadcastPubSubTypes.h"

namespace roadcast {
namespace {

using testing::ChildProcess;
using namespace std::chrono_literals;

// Samples of `source` by sequence number, until `count` arrived or the timeout.
template <typename T, typename PST>
std::map<std::uint64_t, T> collect(dds::Reader<T, PST>& reader, const std::string& source, std::size_t count,
                                   std::chrono::milliseconds timeout) {
  std::map<std::uint64_t, T> out;
  const auto end = std::chrono::steady_clock::now() + timeout;
  T s;
  while (out.size() < count && std::chrono::steady_clock::now() < end) {
    reader.wait(50ms);
    while (reader.take(s)) {
      if (s.source_id() == source) out[s.sequence_number()] = s;
    }
  }
  return out;
}

TEST(Pipeline, FourServicesForecastEveryAgentAsTheLibraryDoes) {
  const int domain = 70;
  // A 1 s theta' window, so that behavior labels are defined within this short scene.
  const std::string graph_config_path = ::testing::TempDir() + "/pipeline_graph.pbtxt";
  std::ofstream(graph_config_path) << "degree { window_s: 1.0 }\n";
  config::GraphServiceConfig graph_config;
  core::load_text_proto(graph_config_path, graph_config);

  const std::string d = std::to_string(domain);
  std::vector<std::unique_ptr<ChildProcess>> services;
  services.push_back(std::make_unique<ChildProcess>(ROADCAST_SERVICE_DIR "/roadcast-graph",
                                                    std::vector<std::string>{"--domain", d, "--config", graph_config_path}));
  for (const char* s : {"trajectory", "spectral", "behavior"}) {
    services.push_back(std::make_unique<ChildProcess>(std::string(ROADCAST_SERVICE_DIR "/roadcast-") + s,
                                                      std::vector<std::string>{"--domain", d}));
  }
  dds::DdsParticipant p(domain, ROADCAST_DEFAULT_DDS_PROFILE);
  dds::Writer<::roadcast::AgentFrame, ::roadcast::AgentFramePubSubType> writer(p, dds::kAgentsTopic, dds::data_writer_qos());
  dds::Reader<::roadcast::TrajectoryForecast, ::roadcast::TrajectoryForecastPubSubType> trajectories(
      p, dds::kTrajectoryForecastTopic, dds::data_reader_qos());
  dds::Reader<::roadcast::BehaviorForecast, ::roadcast::BehaviorForecastPubSubType> behaviors(p, dds::kBehaviorTopic,
                                                                                            dds::data_reader_qos());
  ASSERT_TRUE(dds::wait_for_matched(writer, 2, 30s)) << "graph and trajectory services subscribe to rc/agents";
  ASSERT_TRUE(dds::wait_for_matched(trajectories, 1, 30s));
  ASSERT_TRUE(dds::wait_for_matched(behaviors, 1, 30s));
  // The services must also have matched each other: a probe source must come all the way through
  // to rc/behavior before the scene is sent.
  {
    core::Frame probe;
    probe.agents.resize(1);
    bool through = false;
    for (std::uint64_t k = 0; k < 600 && !through; ++k) {
      probe.stamp_ns = static_cast<std::int64_t>(k + 1) * 1'000'000;
      probe.sequence = k;
      ::roadcast::AgentFrame s = dds::to_agent_frame("probe", probe);
      writer.write(s);
      through = !collect(behaviors, "probe", 1, 50ms).empty();
    }
    ASSERT_TRUE(through) << "the chain graph -> spectral -> behavior never connected";
  }

  config::SyntheticConfig sc;
  sc.set_agents(40);
  sc.set_duration_s(2.5);
  sc.set_warmup_s(5);
  sc.set_density_per_km_lane(40);
  const core::Scene scene = data::generate_synthetic_scene(sc).scene;
  for (const core::Frame& f : scene.frames) {
    ::roadcast::AgentFrame s = dds::to_agent_frame("pipe", f);
    ASSERT_TRUE(writer.write(s));
    std::this_thread::sleep_for(3ms);
  }
  const std::size_t n = scene.frames.size();
  const auto traj = collect(trajectories, "pipe", n, 30s);
  const auto beh = collect(behaviors, "pipe", n, 30s);
  ASSERT_EQ(traj.size(), n);
  ASSERT_EQ(beh.size(), n);

  // The same frames through the lib/ stages, in process.
  graph::GraphStage graph_stage(graph_config);
  config::TrajectoryServiceConfig tc;
  forecast::TrajectoryStage trajectory_stage(tc, learned::make_trajectory_predictor(tc));
  ASSERT_EQ(trajectory_stage.predictor().method().rfind("stream1-synthetic", 0), 0u);
  ASSERT_LT(static_cast<int>(tc.history_samples()) + 2, static_cast<int>(scene.frames.size()))
      << "long enough for the model to forecast, not only the baseline";
  config::SpectralServiceConfig spc;
  forecast::SpectralStage spectral_stage(spc, learned::make_spectrum_predictor(spc));
  config::BehaviorServiceConfig bc;
  const behavior::Thresholds thresholds{bc.behavior().lambda1(), bc.behavior().lambda2()};
  std::map<core::AgentId, int> seen;
  std::size_t labelled = 0;
  for (std::size_t i = 0; i < n; ++i) {
    core::Frame f = scene.frames[i];
    for (const auto& a : f.agents) ++seen[a.id];
    const auto& t = traj.at(f.sequence);
    EXPECT_EQ(t.stamp_ns(), f.stamp_ns);
    EXPECT_EQ(t.method(), trajectory_stage.predictor().method()) << "the shipped stream 1 model, baseline for short tracks";
    const auto expected_t = trajectory_stage.process("pipe", f);
    ASSERT_EQ(t.agents().size(), expected_t.forecasts.size());
    std::size_t old_enough = 0;
    for (const auto& [id, count] : seen) old_enough += count >= 2;
    EXPECT_EQ(t.agents().size(), i == 0 ? 0u : old_enough) << "every agent seen twice is forecast";
    for (std::size_t a = 0; a < t.agents().size(); ++a) {
      EXPECT_EQ(t.agents()[a].agent_id(), expected_t.forecasts[a].id);
      const auto& got = t.agents()[a].modes().at(0).steps();
      const auto& want = expected_t.forecasts[a].steps;
      ASSERT_EQ(got.size(), want.size());
      EXPECT_EQ(got.back().mean_x_m(), want.back().mean_x_m);
      EXPECT_EQ(got.back().sigma_y_m(), want.back().sigma_y_m);
    }

    core::Frame g = scene.frames[i];
    const auto gr = graph_stage.process("pipe", g);
    ASSERT_TRUE(gr.graph);
    std::string error;
    auto obs = dds::to_spectrum_observation(dds::to_graph_message("pipe", g, *gr.graph, *gr.degrees),
                                            spc.variant(), error);
    ASSERT_TRUE(obs) << error;
    const auto sr = spectral_stage.process("pipe", std::move(*obs));
    ASSERT_TRUE(sr.forecast);
    const auto sm = dds::to_spectrum_forecast_message("pipe", "persistence", *sr.forecast);
    const auto labels = behavior::label_agents(sm.agent_ids(), *dds::forecast_theta_rates(sm, error), thresholds);
    const auto& b = beh.at(g.sequence);
    EXPECT_EQ(b.stamp_ns(), g.stamp_ns);
    ASSERT_EQ(b.agents().size(), labels.size()) << "every agent gets a label";
    for (std::size_t a = 0; a < labels.size(); ++a) {
      EXPECT_EQ(b.agents()[a].agent_id(), labels[a].agent_id);
      EXPECT_EQ(static_cast<int>(b.agents()[a].label()), static_cast<int>(labels[a].label));
      labelled += labels[a].label != behavior::BehaviorLabel::kUnknown;
    }
  }
  EXPECT_GT(labelled, 0u) << "after the 1 s window, agents carry real labels";

  for (auto& s : services) s->signal(SIGTERM);
  const auto start = std::chrono::steady_clock::now();
  for (auto& s : services) EXPECT_EQ(s->wait(2s), 0);
  EXPECT_LT(std::chrono::steady_clock::now() - start, 2s) << "all four stop within 2 s";
}

}  // namespace
}  // namespace roadcast

// What a forecast costs between the stage and the wire, as roadcast-trajectory publishes it: the
// stage's forecasts converted to the IDL sample (steps::to_trajectory_message) and that sample
// serialized to CDR by its type support, for every agent of a frame (6 modes of 30 steps). And
// what roadcast-autoware adds to such a frame: the forecast sample read into the join, the frame
// built as Autoware's objects (steps::AutowareStep, both samples), the PredictedObjects message
// converted and serialized. And what roadcast-view sends for such a frame: its SceneUpdate built
// and written as JSON text. Run: build/bin/bench_messages
#include <benchmark/benchmark.h>

#include "roadcast_dds/autoware_perceptionPubSubTypes.h"
#include "roadcast_dds/roadcastPubSubTypes.h"
#include "runtime/service_counters.h"
#include "steps/agent_frame_conversion.h"
#include "steps/autoware_step.h"
#include "steps/predicted_objects_message.h"
#include "steps/trajectory_conversion.h"
#include "view/scene_update.h"

namespace {

using namespace roadcast;

std::vector<forecast::AgentForecast> forecasts(int agents) {
  std::vector<forecast::AgentForecast> out(static_cast<std::size_t>(agents));
  for (int a = 0; a < agents; ++a) {
    auto& f = out[static_cast<std::size_t>(a)];
    f.id = static_cast<core::AgentId>(a);
    f.method = "stream1-synthetic-k6";
    f.modes.resize(6);
    for (auto& m : f.modes) {
      m.probability = 1.0 / 6.0;
      m.steps = forecast::GaussianSteps(30);
      for (int s = 0; s < 30; ++s) m.steps.set(static_cast<std::size_t>(s), {100.0 + s, 50.0 - s, 0.1 * s, 0.2 * s, 0.3});
    }
  }
  return out;
}

// `m` serialized to CDR by its type support, once per iteration, into one buffer.
template <typename PubSubType, typename T>
void serialize_each_iteration(benchmark::State& state, T& m) {
  PubSubType type;
  const std::uint32_t size = type.getSerializedSizeProvider(&m)();
  eprosima::fastrtps::rtps::SerializedPayload_t payload(size);
  for (auto _ : state) {
    payload.length = 0;
    payload.pos = 0;
    type.serialize(&m, &payload);
    benchmark::DoNotOptimize(payload.data);
  }
  state.counters["bytes"] = static_cast<double>(size);
}

void TrajectoryMessageConversion(benchmark::State& state) {
  const auto f = forecasts(static_cast<int>(state.range(0)));
  ::roadcast_msgs::msg::TrajectoryForecast m;
  for (auto _ : state) {
    steps::to_trajectory_message("synthetic", 1, 2, "stream1-synthetic-k6", 100'000'000, core::AgentShard(0, 1), f, m);
    benchmark::DoNotOptimize(m.agents().data());
  }
}
BENCHMARK(TrajectoryMessageConversion)->Arg(270)->Unit(benchmark::kMicrosecond);

void TrajectoryMessageSerialization(benchmark::State& state) {
  const auto f = forecasts(static_cast<int>(state.range(0)));
  ::roadcast_msgs::msg::TrajectoryForecast m;
  steps::to_trajectory_message("synthetic", 1, 2, "stream1-synthetic-k6", 100'000'000, core::AgentShard(0, 1), f, m);
  serialize_each_iteration<::roadcast_msgs::msg::TrajectoryForecastPubSubType>(state, m);
}
BENCHMARK(TrajectoryMessageSerialization)->Arg(270)->Unit(benchmark::kMicrosecond);

::roadcast_msgs::msg::TrajectoryForecast trajectory_message(int agents) {
  ::roadcast_msgs::msg::TrajectoryForecast m;
  steps::to_trajectory_message("synthetic", 1, 2, "stream1-synthetic-k6", 100'000'000, core::AgentShard(0, 1), forecasts(agents), m);
  return m;
}

::roadcast_msgs::msg::AgentFrame agent_frame(int agents, std::int64_t stamp_ns, std::uint64_t sequence) {
  core::Frame f;
  f.stamp_ns = stamp_ns;
  f.sequence = sequence;
  for (int a = 0; a < agents; ++a) {
    core::Agent agent;
    agent.id = static_cast<core::AgentId>(a);
    agent.x_m = 100.0 + a;
    agent.y_m = 50.0;
    agent.has_velocity = true;
    agent.vx_mps = 10.0;
    agent.length_m = 4.5;
    agent.width_m = 1.8;
    f.agents.push_back(agent);
  }
  return steps::to_agent_frame("synthetic", f);
}

// roadcast-autoware's whole step for one frame: its agents, then its forecast, out as the message.
void AutowareStepPerFrame(benchmark::State& state) {
  const int agents = static_cast<int>(state.range(0));
  ::roadcast_msgs::msg::TrajectoryForecast forecast = trajectory_message(agents);
  runtime::ServiceCounters counters;
  steps::AutowareStep step(config::AutowareAdapterConfig(), counters);
  ::autoware_perception_msgs::msg::PredictedObjects out;
  std::uint64_t sequence = 2;
  for (auto _ : state) {
    state.PauseTiming();
    const auto frame = agent_frame(agents, 1, sequence);
    forecast.sequence_number(sequence++);
    state.ResumeTiming();
    step.process(frame, out);
    if (!step.process(forecast, out)) state.SkipWithError("the frame did not complete");
    benchmark::DoNotOptimize(out.objects().data());
  }
}
BENCHMARK(AutowareStepPerFrame)->Arg(270)->Unit(benchmark::kMicrosecond);

void AutowareMessageSerialization(benchmark::State& state) {
  const int agents = static_cast<int>(state.range(0));
  runtime::ServiceCounters counters;
  steps::AutowareStep step(config::AutowareAdapterConfig(), counters);
  ::autoware_perception_msgs::msg::PredictedObjects m;
  step.process(agent_frame(agents, 1, 2), m);
  step.process(trajectory_message(agents), m);
  serialize_each_iteration<::autoware_perception_msgs::msg::PredictedObjectsPubSubType>(state, m);
}
BENCHMARK(AutowareMessageSerialization)->Arg(270)->Unit(benchmark::kMicrosecond);

// roadcast-view's work per frame shown: the SceneUpdate (boxes, 6 mode paths, 3 ellipses per
// agent; the DGG's edges) and its JSON text.
void ViewSceneUpdatePerFrame(benchmark::State& state) {
  const int agents = static_cast<int>(state.range(0));
  view::ViewFrame f;
  f.source_id = "synthetic";
  f.frame = steps::to_core_frame(agent_frame(agents, 1, 2));
  f.step_ns = 100'000'000;
  f.forecasts = forecasts(agents);
  // Coordinates as they come, with all their digits (the text of 100.0 is short, of 100.3727... not).
  for (auto& agent : f.frame.agents) agent.x_m += 0.1234567891234 * static_cast<double>(agent.id);
  for (auto& a : f.forecasts) {
    for (auto& m : a.modes) {
      for (std::size_t k = 0; k < m.steps.size(); ++k) {
        const double t = static_cast<double>(k) + 0.1234567891234 * static_cast<double>(a.id);
        m.steps.set(k, {100.0 + 1.0123456789 * t, 50.0 - 0.9876543219 * t, 0.1 + 0.0712345 * t, 0.2 + 0.0812345 * t, 0.3});
      }
    }
  }
  for (int a = 0; a + 1 < agents; ++a) f.edges.emplace_back(a, a + 1);
  f.has_graph = true;
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string text = view::scene_update(f);
    bytes = text.size();
    benchmark::DoNotOptimize(text.data());
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}
BENCHMARK(ViewSceneUpdatePerFrame)->Arg(270)->Unit(benchmark::kMicrosecond);

}  // namespace

// What a forecast costs between the stage and the wire, as roadcast-trajectory publishes it: the
// stage's forecasts converted to the IDL sample (dds::to_trajectory_message) and that sample
// serialized to CDR by its type support, for every agent of a frame (6 modes of 30 steps).
// Run: build/tests/bench/bench_messages
#include <benchmark/benchmark.h>

#include "dds/forecast_conversion.h"
#include "roadcast_dds/roadcastPubSubTypes.h"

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

void TrajectoryMessageConversion(benchmark::State& state) {
  const auto f = forecasts(static_cast<int>(state.range(0)));
  ::roadcast_msgs::msg::TrajectoryForecast m;
  for (auto _ : state) {
    dds::to_trajectory_message("synthetic", 1, 2, "stream1-synthetic-k6", 100'000'000, core::AgentShard(0, 1), f, m);
    benchmark::DoNotOptimize(m.agents().data());
  }
}
BENCHMARK(TrajectoryMessageConversion)->Arg(270)->Unit(benchmark::kMicrosecond);

void TrajectoryMessageSerialization(benchmark::State& state) {
  const auto f = forecasts(static_cast<int>(state.range(0)));
  ::roadcast_msgs::msg::TrajectoryForecast m;
  dds::to_trajectory_message("synthetic", 1, 2, "stream1-synthetic-k6", 100'000'000, core::AgentShard(0, 1), f, m);
  ::roadcast_msgs::msg::TrajectoryForecastPubSubType type;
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
BENCHMARK(TrajectoryMessageSerialization)->Arg(270)->Unit(benchmark::kMicrosecond);

}  // namespace

// Forecast cost per frame as roadcast-trajectory and roadcast-spectral run it: every agent of a
// frame through the shipped stream 1 model (one batched pass) or the constant-velocity baseline,
// and the shipped stream 2 model. Run: build/tests/bench/bench_forecast [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include "forecast/constant_velocity_predictor.h"
#include "forecast/spectrum_predictor.h"
#include "learned/spectrum_predictor_factory.h"
#include "learned/trajectory_predictor_factory.h"

namespace {

using namespace roadcast;

// n agents on parallel lanes at 25 m/s, 20 samples each at 0.1 s.
std::vector<std::deque<forecast::TrackSample>> tracks(int n) {
  std::vector<std::deque<forecast::TrackSample>> out(static_cast<std::size_t>(n));
  for (int a = 0; a < n; ++a) {
    for (int t = 0; t < 20; ++t) out[static_cast<std::size_t>(a)].push_back({t * 100'000'000LL, 20.0 * a + 2.5 * t, 3.5 * (a % 3)});
  }
  return out;
}

void run_trajectory(benchmark::State& state, forecast::TrajectoryPredictor& predictor) {
  const auto all = tracks(static_cast<int>(state.range(0)));
  std::vector<const std::deque<forecast::TrackSample>*> pointers;
  for (const auto& t : all) pointers.push_back(&t);
  for (auto _ : state) {
    auto f = predictor.predict(pointers, {100'000'000, 30});
    benchmark::DoNotOptimize(f.data());
  }
  state.counters["agents"] = static_cast<double>(state.range(0));
}

void Stream1PerFrame(benchmark::State& state) {
  config::TrajectoryServiceConfig c;
  c.set_short_track_fallback(false);
  auto p = learned::make_trajectory_predictor(c);
  run_trajectory(state, *p);
}
BENCHMARK(Stream1PerFrame)->Arg(50)->Arg(145)->Arg(270)->Unit(benchmark::kMicrosecond);

void ConstantVelocityPerFrame(benchmark::State& state) {
  forecast::ConstantVelocityPredictor p({});
  run_trajectory(state, p);
}
BENCHMARK(ConstantVelocityPerFrame)->Arg(50)->Arg(145)->Arg(270)->Unit(benchmark::kMicrosecond);

void Stream2PerFrame(benchmark::State& state) {
  auto p = learned::make_spectrum_predictor(config::SpectralServiceConfig());
  const int n = static_cast<int>(state.range(0));
  std::deque<forecast::SpectrumObservation> history;
  for (int t = 0; t < 20; ++t) {
    forecast::SpectrumObservation o;
    o.stamp_ns = t * 100'000'000LL;
    for (int a = 0; a < n; ++a) o.ids.push_back(static_cast<core::AgentId>(a));
    o.embedding = Eigen::MatrixXd::Constant(n, 4, 0.5);
    o.theta_rate.assign(static_cast<std::size_t>(n), 0.0);
    history.push_back(o);
  }
  for (auto _ : state) {
    auto f = p->predict(history, 30, 100'000'000);
    benchmark::DoNotOptimize(f.embedding.data());
  }
  state.counters["agents"] = n;
}
BENCHMARK(Stream2PerFrame)->Arg(50)->Arg(145)->Arg(270)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();

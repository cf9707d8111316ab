// Forecast cost per frame as roadcast-trajectory, roadcast-spectral and roadcast-behavior run it:
// every agent of a frame through the shipped stream 1 model (one batched pass) or the
// constant-velocity baseline, and the shipped stream 2 model; the trajectory stage on synthetic
// traffic, ordinary and after an overload; the learned behavior stage on the same traffic; and the
// map-based method beside constant velocity on agents driving the lanes of the largest shared
// lanelet2 map (../shared/data/interaction; skipped without it). Run: build/bin/bench_forecast
// [--benchmark_filter=...]
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>

#include <benchmark/benchmark.h>

#include "data/synthetic_road_map.h"
#include "data/synthetic_scene.h"
#include "forecast/constant_velocity_predictor.h"
#include "forecast/spectrum_predictor.h"
#include "forecast/trajectory_stage.h"
#include "inference/behavior_model_loading.h"
#include "inference/learned_behavior_stage.h"
#include "inference/spectrum_predictor_factory.h"
#include "inference/trajectory_predictor_factory.h"
#include "lanes/map_based_predictor.h"
#include "runtime/installed_paths.h"

namespace {

using namespace roadcast;

// n agents on parallel lanes at 25 m/s, 20 samples each at 0.1 s.
std::vector<forecast::Track> tracks(int n) {
  std::vector<forecast::Track> out(static_cast<std::size_t>(n));
  for (int a = 0; a < n; ++a) {
    for (int t = 0; t < 20; ++t) out[static_cast<std::size_t>(a)].push_back({t * 100'000'000LL, 20.0 * a + 2.5 * t, 3.5 * (a % 3)});
  }
  return out;
}

void run_trajectory(benchmark::State& state, forecast::TrajectoryPredictor& predictor) {
  const auto all = tracks(static_cast<int>(state.range(0)));
  std::vector<const forecast::Track*> pointers;
  for (const auto& t : all) pointers.push_back(&t);
  // For a model with graph context, each agent's neighbours as the stage finds them (that search
  // is the stage benchmarks' cost); reading them is this one's.
  forecast::NeighbourTracks neighbours;
  if (const forecast::NeighbourReach reach = predictor.neighbour_reach(); reach.reads()) {
    const double r = reach.radius_m;
    for (const auto* a : pointers) {
      auto& around = neighbours.emplace_back();
      for (const auto* b : pointers) {
        if (a != b && std::hypot(a->back().x_m - b->back().x_m, a->back().y_m - b->back().y_m) < r) around.push_back(b);
      }
    }
  }
  for (auto _ : state) {
    auto f = predictor.predict(pointers, {100'000'000, 30}, neighbours);
    benchmark::DoNotOptimize(f.data());
  }
  state.counters["agents"] = static_cast<double>(state.range(0));
}

void Stream1PerFrame(benchmark::State& state) {
  config::TrajectoryServiceConfig c;
  c.set_short_track_fallback(false);
  auto p = inference::make_trajectory_predictor(c);
  run_trajectory(state, *p);
}
BENCHMARK(Stream1PerFrame)->Arg(50)->Arg(145)->Arg(270)->Unit(benchmark::kMicrosecond);

void ConstantVelocityPerFrame(benchmark::State& state) {
  forecast::ConstantVelocityPredictor p({});
  run_trajectory(state, p);
}
BENCHMARK(ConstantVelocityPerFrame)->Arg(50)->Arg(145)->Arg(270)->Unit(benchmark::kMicrosecond);

// The shared lanelet2 map with the most lanelets, loaded once; null without the shared data.
std::shared_ptr<const lanes::MapLanes> largest_shared_map() {
  static const std::shared_ptr<const lanes::MapLanes> lanes = []() -> std::shared_ptr<const lanes::MapLanes> {
    const std::filesystem::path maps = std::filesystem::path(ROADCAST_SHARED_DATA) / "interaction" / "maps";
    if (!std::filesystem::exists(maps)) return nullptr;
    std::shared_ptr<const lanes::MapLanes> best;
    for (const auto& e : std::filesystem::directory_iterator(maps)) {
      config::MapConfig c;
      c.set_path(e.path().string());
      auto m = inference::load_map_lanes(c, ".");
      if (!best || m->map.lanelets.size() > best->map.lanelets.size()) best = std::move(m);
    }
    return best;
  }();
  return lanes;
}

// n agents on the map's road lanelets in turn, each part way along its lane at 8 m/s with 20
// samples at 0.1 s behind it along the lane's direction there.
std::vector<forecast::Track> tracks_on(const lanes::MapLanes& lanes, int n) {
  std::vector<std::size_t> roads;
  for (std::size_t i = 0; i < lanes.map.lanelets.size(); ++i) {
    if (lanes.map.lanelets[i].kind == map::LaneletKind::kRoad && !lanes.centerlines[i].empty()) roads.push_back(i);
  }
  std::vector<forecast::Track> out(static_cast<std::size_t>(n));
  for (int a = 0; a < n; ++a) {
    const lanes::ArcPath& center = lanes.centerlines[roads[static_cast<std::size_t>(a) % roads.size()]];
    const double s = center.length_m() * (0.2 + 0.6 * static_cast<double>(a % 7) / 7.0);
    const map::Point2 p = center.point_at(s, 0.0);
    const double h = center.heading_at(s);
    for (int t = 0; t < 20; ++t) {
      const double back_m = 8.0 * 0.1 * (19 - t);
      out[static_cast<std::size_t>(a)].push_back({t * 100'000'000LL, p[0] - back_m * std::cos(h), p[1] - back_m * std::sin(h)});
    }
  }
  return out;
}

void run_on_map(benchmark::State& state, forecast::TrajectoryPredictor& predictor, const lanes::MapLanes& lanes) {
  const auto all = tracks_on(lanes, static_cast<int>(state.range(0)));
  std::vector<const forecast::Track*> pointers;
  for (const auto& t : all) pointers.push_back(&t);
  std::size_t modes = 0;
  for (auto _ : state) {
    auto f = predictor.predict(pointers, {100'000'000, 30}, {});
    modes = 0;
    for (const auto& p : f) modes += p ? p->modes.size() : 0;
    benchmark::DoNotOptimize(f.data());
  }
  state.counters["agents"] = static_cast<double>(state.range(0));
  state.counters["modes"] = static_cast<double>(modes);
  state.counters["lanelets"] = static_cast<double>(lanes.map.lanelets.size());
}

void MapBasedPerFrame(benchmark::State& state) {
  const auto lanes = largest_shared_map();
  if (!lanes) return state.SkipWithError("no ../shared/data/interaction/maps on this machine");
  lanes::MapBasedPredictor p(lanes, {});
  run_on_map(state, p, *lanes);
}
BENCHMARK(MapBasedPerFrame)->Arg(50)->Arg(145)->Arg(270)->Unit(benchmark::kMicrosecond);

// The same agents on the same map through the baseline: the ratio in one run.
void ConstantVelocityOnMapPerFrame(benchmark::State& state) {
  const auto lanes = largest_shared_map();
  if (!lanes) return state.SkipWithError("no ../shared/data/interaction/maps on this machine");
  forecast::ConstantVelocityPredictor p({5, 0.3, 0.5});
  run_on_map(state, p, *lanes);
}
BENCHMARK(ConstantVelocityOnMapPerFrame)->Arg(270)->Unit(benchmark::kMicrosecond);

void Stream2PerFrame(benchmark::State& state) {
  auto p = inference::make_spectrum_predictor(config::SpectralServiceConfig());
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

// The trajectory stage (tracks, stream 1, the fallback) on 270 synthetic agents at 10 Hz, timed
// over the 20 frames that follow 3 s of ordinary frames, or 3 s of ordinary frames and then 1 s
// of frames at 30 times the rate (the overload of faults_test: the same scene, stamps 3.3 ms
// apart). Frames that fast leave tracks the model has never seen, and before subnormal floats
// were flushed (nn/flush_subnormals.h) its saturated gates made the frames after them cost 1.45
// times an ordinary one here (7.2 against 4.95 ms), and up to 2.6 times after faults_test's 5 s.
// On its map: the same stage with MAP_BASED on the synthetic road's lanelet2 map
// (data/synthetic_road_map.h), against the ordinary stage without a map. With lanes: stream 1
// reading that map's lanes (the shipped stream1-lanes-synthetic model, as the demo serves it).
enum class StageRun { kOrdinary, kAfterOverload, kOnItsMap, kLanesModelOnItsMap };
void TrajectoryStageOnSyntheticTraffic(benchmark::State& state, StageRun run) {
  const bool after_overload = run == StageRun::kAfterOverload;
  config::SyntheticConfig synthetic;
  synthetic.set_agents(270);
  synthetic.set_duration_s(20);
  synthetic.set_warmup_s(5);
  const core::Scene scene = data::generate_synthetic_scene(synthetic).scene;
  config::TrajectoryServiceConfig c;
  const std::filesystem::path map_file = std::filesystem::temp_directory_path() / "roadcast-bench-synthetic-road.osm";
  if (run == StageRun::kOnItsMap || run == StageRun::kLanesModelOnItsMap) {
    std::ofstream(map_file) << data::synthetic_road_map_osm(synthetic);
    c.mutable_map()->set_path(map_file.string());
    c.mutable_map()->mutable_projector()->set_type(config::MapProjector::LOCAL);
  }
  if (run == StageRun::kOnItsMap) c.set_predictor(config::TrajectoryServiceConfig::MAP_BASED);
  if (run == StageRun::kLanesModelOnItsMap) c.set_lanes_model_path(runtime::data_file("models/stream1-lanes-synthetic.rcmodel"));
  for (auto _ : state) {
    state.PauseTiming();
    std::int64_t now_ns = 0;
    std::uint64_t sequence = 0;
    forecast::TrajectoryStage stage(c, inference::make_trajectory_predictor(c), {}, [&] { return now_ns; });
    const auto send = [&](int frames, std::int64_t period_ns) {
      for (int i = 0; i < frames; ++i, now_ns += period_ns) {
        core::Frame f = scene.frames[sequence % scene.frames.size()];
        f.stamp_ns = now_ns;
        f.sequence = sequence++;
        benchmark::DoNotOptimize(stage.process("bench", f).output->data());
      }
    };
    send(30, 100'000'000);
    if (after_overload) send(300, 100'000'000 / 30);
    state.ResumeTiming();
    send(20, 100'000'000);
  }
  state.counters["s_per_frame"] = benchmark::Counter(20.0, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK_CAPTURE(TrajectoryStageOnSyntheticTraffic, ordinary, StageRun::kOrdinary)->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(TrajectoryStageOnSyntheticTraffic, after_overload, StageRun::kAfterOverload)
    ->Iterations(5)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(TrajectoryStageOnSyntheticTraffic, on_its_map, StageRun::kOnItsMap)->Iterations(5)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(TrajectoryStageOnSyntheticTraffic, lanes_model_on_its_map, StageRun::kLanesModelOnItsMap)
    ->Iterations(5)
    ->Unit(benchmark::kMillisecond);

// The learned behavior stage (tracks, features of every agent against the others, the classifier)
// per frame of n synthetic agents at 10 Hz, after 3 s of frames have filled the tracks.
void LearnedBehaviorStageOnSyntheticTraffic(benchmark::State& state) {
  config::SyntheticConfig synthetic;
  synthetic.set_agents(static_cast<int>(state.range(0)));
  synthetic.set_duration_s(10);
  const core::Scene scene = data::generate_synthetic_scene(synthetic).scene;
  const config::BehaviorServiceConfig c;
  const inference::LoadedBehaviorModel loaded = inference::load_behavior_model(c);
  std::int64_t now_ns = 0;
  std::uint64_t sequence = 0;
  inference::LearnedBehaviorStage stage(c, loaded.model, loaded.model_id, {}, [&] { return now_ns; });
  const auto send = [&] {
    core::Frame f = scene.frames[sequence % scene.frames.size()];
    f.stamp_ns = now_ns;
    f.sequence = sequence++;
    now_ns += 100'000'000;
    return stage.process("bench", f).output->size();
  };
  for (int i = 0; i < 30; ++i) send();
  for (auto _ : state) benchmark::DoNotOptimize(send());
  state.counters["agents"] = static_cast<double>(state.range(0));
}
BENCHMARK(LearnedBehaviorStageOnSyntheticTraffic)->Arg(50)->Arg(145)->Arg(270)->Unit(benchmark::kMicrosecond);

}  // namespace

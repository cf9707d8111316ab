// Graph stage cost per frame: DGG + canonical spectrum + alignment + accumulated degrees, as the
// roadcast-graph service runs it. Run: build/bin/bench_graph [--benchmark_filter=...]
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <map>

#include <benchmark/benchmark.h>

#include "data/dataset_reader.h"
#include "data/synthetic_scene.h"
#include "graph/component_eigensolver.h"
#include "graph/graph_processor.h"
#include "graph/graph_stage.h"
#include "loadtest/process_usage.h"

namespace {

using namespace roadcast;

const core::Scene& synthetic_scene(int agents, int density) {
  static std::map<std::pair<int, int>, core::Scene> cache;
  auto it = cache.find({agents, density});
  if (it == cache.end()) {
    config::SyntheticConfig c;
    c.set_agents(agents);
    c.set_density_per_km_lane(density);
    c.set_duration_s(20);
    c.set_warmup_s(20);
    it = cache.emplace(std::make_pair(agents, density), data::generate_synthetic_scene(c).scene).first;
  }
  return it->second;
}

void run_scene(benchmark::State& state, const core::Scene& scene) {
  graph::GraphProcessor processor({}, {}, {});
  std::size_t frame = 0, edges = 0, agents = 0;
  for (auto _ : state) {
    const graph::GraphFrame g = processor.process(scene.frames[frame]).value();
    edges += g.graph.edges.size();
    agents += g.graph.ids.size();
    benchmark::DoNotOptimize(g.spectrum.components.data());
    if (++frame == scene.frames.size()) frame = 0;
  }
  state.counters["agents"] = benchmark::Counter(static_cast<double>(agents), benchmark::Counter::kAvgIterations);
  state.counters["edges"] = benchmark::Counter(static_cast<double>(edges), benchmark::Counter::kAvgIterations);
}

// args: agents, vehicles per km and lane (15 = free flow, the synthetic default; 60 = dense)
void BM_GraphStageSynthetic(benchmark::State& state) {
  run_scene(state, synthetic_scene(static_cast<int>(state.range(0)), static_cast<int>(state.range(1))));
}
BENCHMARK(BM_GraphStageSynthetic)
    ->ArgsProduct({{50, 145, 270, 1000}, {15, 60}})
    ->ArgNames({"agents", "density"})
    ->Unit(benchmark::kMicrosecond);

void BM_GraphStageLyft(benchmark::State& state) {
  static const std::string path = std::string(ROADCAST_SHARED_DATA) + "/lyft_single_scene/lyft_single_scene_agents.csv";
  if (!std::filesystem::exists(path)) {
    state.SkipWithError("no ../shared/data/lyft_single_scene on this machine");
    return;
  }
  static const core::Scene scene = [] {
    core::ReadReport r;
    return data::read_scene_file(path, std::nullopt, r);
  }();
  run_scene(state, scene);
}
BENCHMARK(BM_GraphStageLyft)->Unit(benchmark::kMicrosecond);

// A crowd: `agents` on a square grid of side side_m, one frame (every iteration the next stamp).
core::Frame crowd_frame(int agents, double side_m) {
  core::Frame f;
  const int per_row = static_cast<int>(std::ceil(std::sqrt(agents)));
  for (int i = 0; i < agents; ++i) {
    core::Agent a;
    a.id = static_cast<core::AgentId>(i + 1);
    a.x_m = side_m * (i % per_row) / per_row;
    a.y_m = side_m * (i / per_row) / per_row;
    f.agents.push_back(a);
  }
  return f;
}

// The cost limit (GraphConfig.max_edges) at work: args agents and the crowd's side in m. 3,000
// within 8 m is the hostile frame (4.5 M edges), refused; 500 within 45 m has about
// 17,800 edges, under the default limit of 20,000: about the most a legal frame costs.
void BM_GraphStageCrowd(benchmark::State& state) {
  graph::GraphStage stage{config::GraphServiceConfig()};
  core::Frame f = crowd_frame(static_cast<int>(state.range(0)), static_cast<double>(state.range(1)));
  std::size_t refused = 0, edges = 0;
  for (auto _ : state) {
    core::Frame frame = f;
    frame.stamp_ns += 1;
    frame.sequence += 1;
    f.stamp_ns = frame.stamp_ns;
    f.sequence = frame.sequence;
    const graph::GraphStageResult r = stage.process("crowd", frame);
    refused += !r.output;
    if (r.output) edges += r.output->frame.graph.edges.size();
  }
  state.counters["refused"] = benchmark::Counter(static_cast<double>(refused), benchmark::Counter::kAvgIterations);
  state.counters["edges"] = benchmark::Counter(static_cast<double>(edges), benchmark::Counter::kAvgIterations);
}
// The graph service's memory at its process budget (SourceLimits.max_tracked_agents_total,
// 100,000): 24 sources of 5,000 agents (the frame limit), each frame grouping every agent with two
// others it has not met, 130 frames a source, so that each agent's neighbour memory fills
// (max_remembered_neighbours, 256). The budget holds 20 of the 24; without it 64 sources at
// max_tracked_agents (20,000) would hold 1.28 million. Counters: the resident growth, the agents
// held and their cost each.
void BM_GraphStageMemoryAtTheAgentBudget(benchmark::State& state) {
  constexpr int kSources = 24, kAgents = 5000, kFrames = 130;
  for (auto _ : state) {
    graph::GraphStage stage{config::GraphServiceConfig()};
    const double start_mb = loadtest::read_process_usage(::getpid()).value_or(loadtest::ProcessUsage{}).rss_mb;
    for (int s = 0; s < kSources; ++s) {
      std::string id = "source-";
      id += std::to_string(s);
      for (int k = 0; k < kFrames; ++k) {
        core::Frame f;
        f.stamp_ns = 100'000'000LL * (k + 1);
        f.sequence = static_cast<std::uint64_t>(k);
        const long long stride = 1 + (k * 37) % (kAgents - 1);  // a new permutation of the ids each frame
        for (int g = 0; g < kAgents; ++g) {
          core::Agent a;
          a.id = static_cast<core::AgentId>((g * stride) % kAgents + 1);
          a.x_m = 100.0 * (g / 3);  // groups of three, 100 m apart
          a.y_m = 2.0 * (g % 3);
          f.agents.push_back(a);
        }
        benchmark::DoNotOptimize(stage.process(id, f).output);
      }
    }
    const double growth_mb = loadtest::read_process_usage(::getpid()).value_or(loadtest::ProcessUsage{}).rss_mb - start_mb;
    state.counters["rss_growth_mb"] = growth_mb;
    state.counters["agents_held"] = static_cast<double>(stage.tracked_agents());
    state.counters["sources_held"] = static_cast<double>(stage.sources());
    state.counters["kb_per_agent"] = growth_mb * 1024.0 / static_cast<double>(stage.tracked_agents());
  }
}
BENCHMARK(BM_GraphStageMemoryAtTheAgentBudget)->Iterations(1)->Unit(benchmark::kSecond);

BENCHMARK(BM_GraphStageCrowd)->Args({3000, 8})->Args({500, 45})->ArgNames({"agents", "side_m"})->Unit(benchmark::kMillisecond);

// One connected component (a platoon 4 m apart, three lanes) of n agents, 4 smallest eigenpairs:
// where Spectra's shift-invert overtakes the dense solve (SpectrumConfig.dense_max_agents).
Eigen::SparseMatrix<double> platoon_laplacian(int n) {
  std::vector<core::AgentId> ids;
  std::vector<Eigen::Vector2d> p;
  for (int i = 0; i < n; ++i) {
    ids.push_back(i + 1);
    p.emplace_back(4.0 * (i / 3), 3.5 * (i % 3));
  }
  return graph::build_traffic_graph(ids, p, {}).value().component_laplacians().at(0);
}

void BM_ComponentDense(benchmark::State& state) {
  const auto l = platoon_laplacian(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(graph::smallest_eigenpairs_dense(l, 4).values.data());
}
void BM_ComponentSparse(benchmark::State& state) {
  const auto l = platoon_laplacian(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(graph::smallest_eigenpairs_sparse(l, 4).values.data());
}
BENCHMARK(BM_ComponentDense)->Arg(16)->Arg(32)->Arg(64)->Arg(96)->Arg(128)->Arg(256)->Arg(512)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ComponentSparse)->Arg(16)->Arg(32)->Arg(64)->Arg(96)->Arg(128)->Arg(256)->Arg(512)->Arg(1000)->Unit(benchmark::kMicrosecond);

}  // namespace

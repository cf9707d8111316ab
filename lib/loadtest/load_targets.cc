#include "loadtest/load_targets.h"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "loadtest/load_matrix.h"

namespace roadcast::loadtest {

const TopicPath* topic_path(const std::string& topic) {
  static const std::map<std::string, TopicPath> paths = {
      {"rc/graph", {{"rc/agents", "rc/graph"}, {"roadcast-graph"}}},
      {"rc/trajectory_forecast", {{"rc/agents", "rc/trajectory_forecast"}, {"roadcast-trajectory"}}},
      {"rc/spectrum_forecast", {{"rc/agents", "rc/graph", "rc/spectrum_forecast"}, {"roadcast-graph", "roadcast-spectral"}}},
      // The default behavior method: the learned classifier on rc/agents.
      {"rc/behavior", {{"rc/agents", "rc/behavior"}, {"roadcast-behavior"}}},
  };
  const auto it = paths.find(topic);
  return it == paths.end() ? nullptr : &it->second;
}

std::optional<PathCost> path_cost(const report::LoadCase& c, const std::string& topic) {
  const TopicPath* path = topic_path(topic);
  if (path == nullptr) return std::nullopt;
  PathCost cost;
  for (const std::string& hop : path->hops) {
    const auto f = std::find_if(c.floor().begin(), c.floor().end(), [&](const report::FloorHop& h) { return h.topic() == hop; });
    if (f == c.floor().end()) return std::nullopt;
    cost.hops_p50_ms += f->latency().p50_ms();
  }
  for (const std::string& stage : path->stages) {
    double p50 = -1, p99 = 0;
    for (const report::ServiceLoad& s : c.services()) {
      if (s.service() != stage && s.service().rfind(stage + "#", 0) != 0) continue;  // roadcast-trajectory#2: a second worker
      p50 = std::max(p50, s.processing_p50_ms());
      p99 = std::max(p99, s.processing_p99_ms());
    }
    if (p50 < 0) return std::nullopt;
    cost.compute_p50_ms += p50;
    cost.compute_p99_ms += p99;
  }
  return cost;
}

const report::LoadCase* find_case(const report::LoadTestReport& r, const std::string& name) {
  for (const report::LoadCase& c : r.cases()) {
    if (c.name() == name && c.topics_size() > 0) return &c;
  }
  return nullptr;
}

const report::TopicLoad* find_topic(const report::LoadCase& c, const std::string& topic) {
  for (const report::TopicLoad& t : c.topics()) {
    if (t.topic() == topic) return &t;
  }
  return nullptr;
}

namespace {

const report::BenchmarkFigure* find_benchmark(const report::LoadTestReport& r, const std::string& name) {
  for (const report::BenchmarkFigure& b : r.benchmarks()) {
    if (b.name() == name) return &b;
  }
  return nullptr;
}

report::TargetCheck check(const std::string& target, bool measured, const std::string& what, bool met) {
  report::TargetCheck t;
  t.set_target(target);
  t.set_measured_in_run(measured);
  t.set_measured(measured ? what : "not measured in this run");
  t.set_met(measured && met);
  return t;
}

std::string latency_why(const report::LoadCase& c, const report::TopicLoad& t) {
  const auto cost = path_cost(c, t.topic());
  if (!cost) return "";
  return fmt::format(
      "on its path the bare hops take {:.2f} ms and the stages compute {:.2f} ms at their p50 (end to end p50 "
      "{:.1f} ms), but {:.1f} ms at their p99 (end to end {:.1f} ms): the stages share the machine's cores with "
      "the {} other processes of the case, which work on the same frame at the same moment",
      cost->hops_p50_ms, cost->compute_p50_ms, t.latency().p50_ms(), cost->compute_p99_ms, t.latency().p99_ms(), c.services_size() - 1);
}

report::TargetCheck latency_target(const report::LoadTestReport& r, const std::string& topic, double limit_ms, const std::string& target,
                                   unsigned workers) {
  const report::LoadCase* c = find_case(r, synthetic_case_name(270, 10, workers));
  const report::TopicLoad* t = c ? find_topic(*c, topic) : nullptr;
  if (t == nullptr || t->latency().samples() == 0) return check(target, false, "", false);
  const double p99 = t->latency().p99_ms();
  report::TargetCheck out = check(target, true, fmt::format("p99 {:.1f} ms ({:.2f}x the limit)", p99, p99 / limit_ms), p99 < limit_ms);
  if (!out.met()) out.set_why(latency_why(*c, *t));
  return out;
}

std::uint64_t drops(const report::LoadCase& c) {
  std::uint64_t n = 0;
  for (const report::TopicLoad& t : c.topics()) n += t.missing();
  for (const report::ServiceLoad& s : c.services()) n += s.dropped();
  return n;
}

// Every stage's whole frames at least at `rate_hz` (within 2 %: the window's edges), none missing,
// no queue growing (second half's median latency at most twice the first's plus 5 ms), and no
// service's memory growing by more than 10 % of its peak.
report::TargetCheck sustained_target(const report::LoadTestReport& r, unsigned workers, double rate_hz) {
  const std::string target = fmt::format("Lyft scene: {:g} frames/s sustained through all four stages, {} trajectory worker{}", rate_hz,
                                         workers, workers == 1 ? "" : "s");
  const report::LoadCase* c = find_case(r, lyft_case_name(rate_hz, workers));
  if (c == nullptr) return check(target, false, "", false);
  double slowest = 1e300;
  bool growing_queue = false;
  for (const char* name : stage_topics()) {
    const report::TopicLoad* t = find_topic(*c, name);
    if (t == nullptr) return check(target, false, "", false);
    slowest = std::min(slowest, t->throughput_hz());
    growing_queue |= t->second_half_p50_ms() > 2 * t->first_half_p50_ms() + 5;
  }
  bool growing_memory = false;
  for (const report::ServiceLoad& s : c->services()) growing_memory |= s.rss_growth_mb() > 0.1 * s.peak_rss_mb();
  const std::uint64_t lost = drops(*c);
  const std::string what = fmt::format("slowest stage {:.0f} frames/s ({:.2f}x), {} frames lost{}{}", slowest, slowest / rate_hz, lost,
                                       growing_queue ? ", latency growing" : "", growing_memory ? ", memory growing" : "");
  return check(target, true, what, slowest >= 0.98 * rate_hz && lost == 0 && !growing_queue && !growing_memory);
}

report::TargetCheck benchmark_target(const report::LoadTestReport& r, const std::string& benchmark, double limit_ms,
                                     const std::string& target) {
  const report::BenchmarkFigure* b = find_benchmark(r, benchmark);
  if (b == nullptr) return check(target, false, "", false);
  return check(target, true, fmt::format("{:.3f} ms ({:.2f}x the limit)", b->median_ms(), b->median_ms() / limit_ms),
               b->median_ms() < limit_ms);
}

}  // namespace

std::vector<report::TargetCheck> check_targets(const report::LoadTestReport& r) {
  std::vector<report::TargetCheck> out;
  for (const unsigned workers : {1u, 2u}) {
    const std::string where = workers == 1 ? "270 agents @ 10 Hz" : "270 agents @ 10 Hz, 2 trajectory workers";
    out.push_back(latency_target(r, "rc/trajectory_forecast", 10, where + ": p99 agents -> trajectory forecast < 10 ms", workers));
    out.push_back(latency_target(r, "rc/behavior", 20, where + ": p99 agents -> behavior < 20 ms", workers));
    const std::string target = where + ": no drops";
    const report::LoadCase* c = find_case(r, synthetic_case_name(270, 10, workers));
    out.push_back(c ? check(target, true, fmt::format("{} frames lost", drops(*c)), drops(*c) == 0) : check(target, false, "", false));
  }
  out.push_back(sustained_target(r, 1, 200));
  out.push_back(sustained_target(r, 2, 200));
  out.push_back(benchmark_target(r, "BM_GraphStageSynthetic/agents:270/density:15", 1.0,
                                 "graph + spectrum per frame at 270 agents < 1 ms (bench_graph)"));
  out.push_back(benchmark_target(r, "Stream1PerFrame/270", 2.0, "trajectory inference per frame at 270 agents < 2 ms (bench_forecast)"));
  report::TargetCheck& inference = out.back();
  if (inference.measured_in_run() && !inference.met() && r.stream1_mflop_per_agent() > 0) {
    const double mflop = 270 * r.stream1_mflop_per_agent();
    const double ms = find_benchmark(r, "Stream1PerFrame/270")->median_ms();
    inference.set_why(
        fmt::format("the served stream 1 model is {:.0f} MFLOP per frame at 270 agents, done at {:.0f} GFLOP/s on one "
                    "core; under 2 ms needs {:.0f} GFLOP/s, or less arithmetic (a smaller or streaming encoder) "
                    "or the work split over cores (sharded workers)",
                    mflop, mflop / ms, mflop / 2.0));
  }
  return out;
}

}  // namespace roadcast::loadtest

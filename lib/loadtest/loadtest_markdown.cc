#include "loadtest/loadtest_markdown.h"

#include <map>
#include <vector>

#include <fmt/format.h>

#include "eval/svg_line_plot.h"
#include "loadtest/load_matrix.h"
#include "loadtest/load_targets.h"

namespace roadcast::loadtest {
namespace {

std::string ms(double v) { return v >= 100 ? fmt::format("{:.0f}", v) : fmt::format("{:.2f}", v); }

void targets_section(std::string& md, const report::LoadTestReport& r) {
  md += "## Targets\n\n| target | measured | met |\n|---|---|---|\n";
  std::string why;
  for (const report::TargetCheck& t : r.targets()) {
    md += fmt::format("| {} | {} | {} |\n", t.target(), t.measured(), !t.measured_in_run() ? "not run" : t.met() ? "yes" : "**no**");
    if (!t.why().empty()) why += fmt::format("- *{}*: {}.\n", t.target(), t.why());
  }
  md += "\n";
  if (!why.empty()) md += "Why the missed ones are missed, from this run's figures:\n\n" + why + "\n";
}

void benchmarks_section(std::string& md, const report::LoadTestReport& r) {
  if (r.benchmarks_size() == 0) return;
  md += "## Compute per frame (Google Benchmark, median of 3 repetitions, in this run)\n\n| benchmark | median (ms) |\n|---|---|\n";
  for (const report::BenchmarkFigure& b : r.benchmarks()) md += fmt::format("| `{}` | {:.3f} |\n", b.name(), b.median_ms());
  md += "\n";
}

void training_section(std::string& md, const report::LoadTestReport& r) {
  if (r.training_size() == 0) return;
  md +=
      "## Training speed\n\nOne training step (forward, loss, backward through time, Adam) of each stream's network on "
      "batches of 64, 256 and 1,024 sequences; RoadCast's `bench_training` beside PyTorch on the same networks, shapes, "
      "losses and optimizer (`tools/train/pytorch_yardstick.py`, medians of 3); the ratio is to RoadCast at the same "
      "batch.\n\n| trainer | batch | sequences/s | PyTorch / RoadCast |\n|---|---|---|---|\n";
  for (const report::TrainingSpeed& t : r.training()) {
    md += fmt::format("| {} | {} | {:.0f} | {:.2f} |\n", t.what(), t.batch(), t.sequences_per_s(), t.ratio_to_roadcast());
  }
  md += "\n";
}

void latency_section(std::string& md, const report::LoadTestReport& r) {
  md +=
      "## End-to-end latency per case\n\nTo receipt of the whole output frame (every shard's part) by the load test's "
      "subscriber, from the source frame's stamp (cases at the scene's own 10 Hz: the replay stamps each frame as it sends "
      "it) or, marked *from input arrival*, from the load test's own receipt of the rc/agents frame (other rates keep the "
      "recorded stamps, so that the stages see tracks at their real spacing). Warm-up frames are not scored. Latency in ms.\n\n"
      "| case | sent (frames/s) | topic | whole / sent | p50 | p90 | p99 | max | frames/s | p50 1st / 2nd half |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const report::LoadCase& c : r.cases()) {
    if (c.topics_size() == 0) {
      md += fmt::format("| {} | | not completed: {} | | | | | | | |\n", c.name(), c.note());
      continue;
    }
    bool first = true;
    for (const report::TopicLoad& t : c.topics()) {
      const auto& l = t.latency();
      const bool has = l.samples() > 0;
      const std::string name = c.name() + (c.latency_from() == "input arrival" ? " *from input arrival*" : "");
      md += fmt::format("| {} | {} | {} | {} / {} | {} | {} | {} | {} | {:.1f} | {} |\n", first ? name : "",
                        first ? fmt::format("{:.1f}", c.send_rate_hz()) : "", t.topic(), t.received(), t.expected(),
                        has ? ms(l.p50_ms()) : "–", has ? ms(l.p90_ms()) : "–", has ? ms(l.p99_ms()) : "–", has ? ms(l.max_ms()) : "–",
                        t.throughput_hz(), has ? ms(t.first_half_p50_ms()) + " / " + ms(t.second_half_p50_ms()) : "–");
      first = false;
    }
    if (!c.completed()) md += fmt::format("| | | not completed: {} | | | | | | | |\n", c.note());
  }
  md += "\n";
}

void floor_section(std::string& md, const report::LoadTestReport& r) {
  md +=
      "## The pipeline over the bare hop\n\nThe floor: a bare Fast DDS publisher and subscriber (separate processes, the same "
      "profile and QoS) sending payloads of each topic's size. For each output, the sum of the bare hops on its path and of "
      "the stages' own compute time (their rc/status p50; of several workers, the slowest) beside the pipeline's p50; the rest is "
      "scheduling and queueing "
      "on 2 shared cores. Cases at 10 Hz, ms.\n\n"
      "| case | topic | payload (KB) | bare hops on its path (p50) | stage compute (p50) | hops + compute | pipeline p50 | pipeline / "
      "(hops + compute) |\n"
      "|---|---|---|---|---|---|---|---|\n";
  for (const report::LoadCase& c : r.cases()) {
    if (c.rate_hz() != 10 || c.floor_size() == 0) continue;
    bool first = true;
    for (const report::TopicLoad& t : c.topics()) {
      const auto cost = path_cost(c, t.topic());
      if (!cost) continue;
      const double hops = cost->hops_p50_ms, compute = cost->compute_p50_ms;
      const double total = hops + compute;
      md += fmt::format("| {} | {} | {:.1f} | {} | {} | {} | {} | {:.1f}x |\n", first ? c.name() : "", t.topic(),
                        static_cast<double>(t.payload_bytes_p50()) / 1024.0, ms(hops), ms(compute), ms(total), ms(t.latency().p50_ms()),
                        total > 0 ? t.latency().p50_ms() / total : 0.0);
      first = false;
    }
  }
  md += "\nBare hop per payload size (p50 / p99 ms):\n\n| case | topic | payload (KB) | p50 | p99 |\n|---|---|---|---|---|\n";
  for (const report::LoadCase& c : r.cases()) {
    if (c.rate_hz() != 10 || c.floor_size() == 0) continue;
    bool first = true;
    for (const report::FloorHop& f : c.floor()) {
      md += fmt::format("| {} | {} | {:.1f} | {} | {} |\n", first ? c.name() : "", f.topic(),
                        static_cast<double>(f.payload_bytes()) / 1024.0, ms(f.latency().p50_ms()), ms(f.latency().p99_ms()));
      first = false;
    }
  }
  md += "\n";
}

void services_section(std::string& md, const report::LoadTestReport& r) {
  md +=
      "## Services per case\n\nCPU in % of one core over the scored window; memory from /proc (peak = VmHWM, growth = RSS at "
      "the end minus after the warm-up); counters and compute time from each service's last rc/status.\n\n"
      "| case | service | CPU % | peak RSS (MB) | RSS growth (MB) | in | out | dropped | rejected | compute p50 / p99 (ms) |\n"
      "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const report::LoadCase& c : r.cases()) {
    bool first = true;
    for (const report::ServiceLoad& s : c.services()) {
      md += fmt::format("| {} | {} | {:.0f} | {:.1f} | {:.1f} | {} | {} | {} | {} | {} / {} |\n", first ? c.name() : "", s.service(),
                        s.cpu_percent(), s.peak_rss_mb(), s.rss_growth_mb(), s.frames_in(), s.frames_out(), s.dropped(), s.rejected(),
                        ms(s.processing_p50_ms()), ms(s.processing_p99_ms()));
      first = false;
    }
  }
  md += "\n";
}

void sharding_section(std::string& md, const report::LoadTestReport& r) {
  std::string rows;
  for (const report::LoadCase& c : r.cases()) {
    const bool synthetic = c.scene() == "synthetic";
    if ((synthetic && c.rate_hz() != kSceneRateHz) || c.secured()) continue;  // one worker only; security's cost apart
    for (const report::TopicLoad& t : c.topics()) {
      if (t.topic() != "rc/trajectory_forecast") continue;
      rows += fmt::format("| {} | {} | {} | {:.1f} | {:.1f} | {} / {} | {} | {} |\n",
                          synthetic ? fmt::format("synthetic, {:.0f} agents", c.agents_mean()) : "Lyft", rate_label(c.rate_hz()),
                          c.trajectory_workers(), c.send_rate_hz(), t.throughput_hz(), t.received(), t.expected(), ms(t.latency().p50_ms()),
                          ms(t.latency().p99_ms()));
    }
  }
  if (rows.empty()) return;
  md +=
      "## Sharding: one and two trajectory workers\n\nWorkers split each frame's agents by id and publish to the same "
      "topic; a frame counts when both parts have arrived, its latency is the later part's.\n\n"
      "| scene | rate asked | workers | sent (frames/s) | whole forecasts/s | whole / sent | p50 (ms) | p99 (ms) |\n"
      "|---|---|---|---|---|---|---|---|\n" +
      rows + "\n";
}

const report::ServiceLoad* service_of(const report::LoadCase& c, const std::string& service) {
  for (const report::ServiceLoad& s : c.services()) {
    if (s.service() == service) return &s;
  }
  return nullptr;
}

// Each secured case beside its unsecured twin of the same run.
void security_section(std::string& md, const report::LoadTestReport& r) {
  std::string rows;
  for (const report::LoadCase& secured : r.cases()) {
    if (!secured.secured() || secured.topics_size() == 0) continue;
    const std::string suffix = ", secured", name = secured.name();
    if (!name.ends_with(suffix)) continue;
    const report::LoadCase* plain = find_case(r, name.substr(0, name.size() - suffix.size()));
    if (plain == nullptr) continue;
    for (const char* topic : {"rc/trajectory_forecast", "rc/behavior"}) {
      const report::TopicLoad *p = find_topic(*plain, topic), *s = find_topic(secured, topic);
      if (p == nullptr || s == nullptr || p->latency().samples() == 0 || s->latency().samples() == 0) continue;
      rows += fmt::format("| {} | {} | {} / {} | {} / {} | {:.2f}x / {:.2f}x | {} / {} | {} / {} |\n", plain->name(), topic,
                          ms(p->latency().p50_ms()), ms(p->latency().p99_ms()), ms(s->latency().p50_ms()), ms(s->latency().p99_ms()),
                          s->latency().p50_ms() / p->latency().p50_ms(), s->latency().p99_ms() / p->latency().p99_ms(), p->received(),
                          p->expected(), s->received(), s->expected());
    }
    const report::ServiceLoad *pt = service_of(*plain, "roadcast-trajectory"), *st = service_of(secured, "roadcast-trajectory");
    if (pt != nullptr && st != nullptr) {
      rows += fmt::format("| | roadcast-trajectory CPU % | {:.0f} | {:.0f} | {:.2f}x | | |\n", pt->cpu_percent(), st->cpu_percent(),
                          pt->cpu_percent() > 0 ? st->cpu_percent() / pt->cpu_percent() : 0.0);
    }
  }
  if (rows.empty()) return;
  md +=
      "## What DDS Security costs\n\nEach secured case (every process secured as its own identity of the keystore, on the secure "
      "loopback profile, the topics protected as its governance says: roadcast-keystore's default encrypts the data and signs "
      "rc/status) beside the same case unsecured, in this run. Latency p50 / p99 in ms.\n\n"
      "| case | topic | unsecured | secured | secured / unsecured | whole / sent, unsecured | secured |\n"
      "|---|---|---|---|---|---|---|\n" +
      rows + "\n";
}

}  // namespace

std::string loadtest_markdown(const report::LoadTestReport& r) {
  std::string md = "# RoadCast load test report\n\n";
  md += fmt::format("Made by `{}`, started {} UTC, {:.0f} s in all.\n\n", r.command(), r.started_utc(), r.wall_s());
  md += fmt::format("- Machine: {}\n- Build: `{}`\n- DDS profile: `{}`\n- Trajectory: `{}`; spectral: `{}`\n\n", r.machine(),
                    r.build_target().empty() ? "not recorded" : r.build_target(), r.dds_profile(), r.trajectory_method(),
                    r.spectral_method());
  md +=
      "Each case starts the four services afresh (so CPU, memory and their compute windows are the case's own), replays "
      "its scene with `roadcast-replay` and subscribes to every output like any consumer would; then it stops "
      "everything it started. Flat out, the replay sends as fast as it can for the case's time: the stages keep the newest "
      "pending frames of each source (`max_pending_per_source`, 8 by default) and count the rest as dropped, so their frames/s is what "
      "they sustain under overload.\n\n";
  targets_section(md, r);
  benchmarks_section(md, r);
  training_section(md, r);
  latency_section(md, r);
  floor_section(md, r);
  services_section(md, r);
  sharding_section(md, r);
  security_section(md, r);
  md += "![latency against agents](latency.svg)\n";
  return md;
}

std::string latency_plot(const report::LoadTestReport& r, double rate_hz) {
  std::vector<eval::LineSeries> series;
  // One trajectory worker for every topic; two workers' trajectory forecasts beside them.
  auto add = [&](const std::string& topic, unsigned workers, const std::string& suffix) {
    eval::LineSeries p50{topic + " p50" + suffix, {}, {}}, p99{topic + " p99" + suffix, {}, {}};
    for (const report::LoadCase& c : r.cases()) {
      if (c.scene() != "synthetic" || c.rate_hz() != rate_hz || c.trajectory_workers() != workers || c.secured()) continue;
      for (const report::TopicLoad& t : c.topics()) {
        if (t.topic() != topic || t.latency().samples() == 0) continue;
        p50.x.push_back(c.agents_mean());
        p50.y.push_back(t.latency().p50_ms());
        p99.x.push_back(c.agents_mean());
        p99.y.push_back(t.latency().p99_ms());
      }
    }
    if (p50.x.empty()) return;
    series.push_back(std::move(p50));
    series.push_back(std::move(p99));
  };
  for (const char* topic : stage_topics()) add(topic, 1, "");
  add("rc/trajectory_forecast", 2, ", 2 workers");
  return eval::svg_line_plot(fmt::format("End-to-end latency against agents, synthetic scenes @ {}", rate_label(rate_hz)), "agents",
                             "latency (ms)", series);
}

}  // namespace roadcast::loadtest

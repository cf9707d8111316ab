#include "load_case_runner.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <fstream>
#include <thread>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "core/stamp.h"
#include "core/wall_clock.h"
#include "dds/status_publisher.h"
#include "floor_probe.h"
#include "loadtest/frame_timeline.h"
#include "loadtest/latency_summary.h"
#include "loadtest/process_usage.h"
#include "runtime/stop_signal.h"

namespace roadcast::loadtest {

using namespace std::chrono_literals;

struct LoadCaseRunner::Arrivals {
  std::string prefix;  // the replay puts it before the case's source id: no other run's samples count
  std::string source;  // the replay's source, locked on its first frame
  std::atomic<std::int64_t> first_received_ns{0};
  std::atomic<std::uint64_t> frames_seen{0}, agents_seen{0}, agents_max{0};  // agents per input frame
  FrameArrivals agents{core::kAgentsTopic}, graph{core::kGraphTopic}, trajectory{core::kTrajectoryForecastTopic},
      spectrum{core::kSpectrumForecastTopic}, behavior{core::kBehaviorTopic};
  std::vector<const FrameArrivals*> outputs() const { return {&graph, &trajectory, &spectrum, &behavior}; }
  std::vector<const FrameArrivals*> topics() const { return {&agents, &graph, &trajectory, &spectrum, &behavior}; }
};

namespace {

const std::vector<std::string> kServices = {"graph", "trajectory", "spectral", "behavior"};

constexpr auto kPollPeriod = 100ms;      // a case's progress and its processes' /proc, while it runs
constexpr auto kDrainPoll = 50ms;        // whether the outputs are in, or the endpoints gone
constexpr auto kStatusPeriod = 1200ms;   // rc/status's period (1 s) and a margin
constexpr double kScoredTail_s = 0.5;    // the replay runs this long past the scored window
constexpr double kCaseOverhead_s = 8.0;  // a case's start, drain and stop, for the time-left estimate
constexpr auto kReplayStop = 2s;         // for roadcast-replay to stop on SIGTERM
constexpr auto kServiceStop = 3s;        // for a service to stop on SIGTERM
constexpr auto kEndpointsGone = 5s;      // for the stopped services' endpoints to be unmatched
constexpr auto kServicesUp = 30s;        // for the services started to match and report
constexpr auto kRunningStatuses = 3s;    // for running services' transient-local statuses to arrive

// "host:pid" (the services' default instance name) -> pid; -1 otherwise.
pid_t pid_of_instance(const std::string& instance) {
  const std::size_t colon = instance.rfind(':');
  if (colon == std::string::npos) return -1;
  char host[256] = {};
  gethostname(host, sizeof(host) - 1);
  if (instance.substr(0, colon) != host) return -1;
  try {
    return static_cast<pid_t>(std::stol(instance.substr(colon + 1)));
  } catch (const std::exception&) {
    return -1;
  }
}

double seconds_between(std::int64_t from_ns, std::int64_t to_ns) { return static_cast<double>(to_ns - from_ns) * 1e-9; }

}  // namespace

LoadCaseRunner::LoadCaseRunner(const LoadTestEnvironment& env)
    : env_(env), participant_(env.domain, env.dds_profile, env.security, env.naming, env.qos_profile) {
  // Every data sample goes to the running case's records if it is the case's source and new.
  auto accept = [this](const std::string& source) -> std::shared_ptr<Arrivals> {
    std::lock_guard<std::mutex> lock(mutex_);
    return current_ && !current_->source.empty() && source == current_->source ? current_ : nullptr;
  };
  agents_ = std::make_unique<TopicRecorder<::roadcast_msgs::msg::AgentFrame, ::roadcast_msgs::msg::AgentFramePubSubType>>(
      participant_, core::kAgentsTopic, participant_.reader_qos(core::kAgentsTopic),
      [this](const ::roadcast_msgs::msg::AgentFrame& s, std::int64_t now, std::uint64_t bytes) {
        std::shared_ptr<Arrivals> a;
        {
          std::lock_guard<std::mutex> lock(mutex_);
          if (!current_ || s.source_id().rfind(current_->prefix, 0) != 0) return;
          if (current_->source.empty()) current_->source = s.source_id();
          if (s.source_id() != current_->source) return;
          a = current_;
        }
        std::int64_t none = 0;
        a->first_received_ns.compare_exchange_strong(none, now);
        a->agents.record(s.sequence_number(), s.stamp_ns(), now, 1, bytes);
        const std::uint64_t n = s.agents().size();
        ++a->frames_seen;
        a->agents_seen += n;
        if (n > a->agents_max.load()) a->agents_max = n;
      });
  graph_ = std::make_unique<TopicRecorder<::roadcast_msgs::msg::TrafficGraph, ::roadcast_msgs::msg::TrafficGraphPubSubType>>(
      participant_, core::kGraphTopic, participant_.reader_qos(core::kGraphTopic),
      [accept](const ::roadcast_msgs::msg::TrafficGraph& s, std::int64_t now, std::uint64_t bytes) {
        if (auto a = accept(s.source_id())) a->graph.record(s.sequence_number(), s.stamp_ns(), now, 1, bytes);
      });
  trajectory_ =
      std::make_unique<TopicRecorder<::roadcast_msgs::msg::TrajectoryForecast, ::roadcast_msgs::msg::TrajectoryForecastPubSubType>>(
          participant_, core::kTrajectoryForecastTopic, participant_.reader_qos(core::kTrajectoryForecastTopic),
          [accept](const ::roadcast_msgs::msg::TrajectoryForecast& s, std::int64_t now, std::uint64_t bytes) {
            if (auto a = accept(s.source_id())) {
              a->trajectory.record(s.sequence_number(), s.stamp_ns(), now, s.shard_count(), bytes);
            }
          });
  spectrum_ = std::make_unique<TopicRecorder<::roadcast_msgs::msg::SpectrumForecast, ::roadcast_msgs::msg::SpectrumForecastPubSubType>>(
      participant_, core::kSpectrumForecastTopic, participant_.reader_qos(core::kSpectrumForecastTopic),
      [accept](const ::roadcast_msgs::msg::SpectrumForecast& s, std::int64_t now, std::uint64_t bytes) {
        if (auto a = accept(s.source_id())) a->spectrum.record(s.sequence_number(), s.stamp_ns(), now, 1, bytes);
      });
  behavior_ = std::make_unique<TopicRecorder<::roadcast_msgs::msg::BehaviorForecast, ::roadcast_msgs::msg::BehaviorForecastPubSubType>>(
      participant_, core::kBehaviorTopic, participant_.reader_qos(core::kBehaviorTopic),
      [accept](const ::roadcast_msgs::msg::BehaviorForecast& s, std::int64_t now, std::uint64_t bytes) {
        if (auto a = accept(s.source_id())) a->behavior.record(s.sequence_number(), s.stamp_ns(), now, 1, bytes);
      });
  status_reader_ = std::make_unique<TopicRecorder<::roadcast_msgs::msg::ServiceStatus, ::roadcast_msgs::msg::ServiceStatusPubSubType>>(
      participant_, core::kStatusTopic, participant_.reader_qos(core::kStatusTopic),
      [this](const ::roadcast_msgs::msg::ServiceStatus& s, std::int64_t, std::uint64_t) {
        std::lock_guard<std::mutex> lock(mutex_);
        status_[s.instance()] = s;
      });
  probes_ = std::make_unique<TopicRecorder<::roadcast_msgs::msg::LoadProbe, ::roadcast_msgs::msg::LoadProbePubSubType>>(
      participant_, core::kLoadProbeTopic, participant_.reader_qos(core::kLoadProbeTopic),
      [this](const ::roadcast_msgs::msg::LoadProbe& s, std::int64_t now, std::uint64_t) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (probing_ && s.stamp_ns() >= probe_start_ns_)
          probe_ms_[s.payload().size()].push_back(static_cast<double>(now - s.stamp_ns()) * 1e-6);
      });
}

LoadCaseRunner::~LoadCaseRunner() = default;

std::string LoadCaseRunner::method_of(const std::string& service) const {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [instance, s] : status_) {
    if (s.service() == service) return s.method();
  }
  return "";
}

std::map<pid_t, ::roadcast_msgs::msg::ServiceStatus> LoadCaseRunner::statuses() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::map<pid_t, ::roadcast_msgs::msg::ServiceStatus> out;
  for (const auto& [instance, s] : status_) out[pid_of_instance(instance)] = s;
  return out;
}

std::vector<LoadCaseRunner::Process> LoadCaseRunner::start_services(const LoadCaseSpec& spec, std::size_t index, std::string& note) {
  std::vector<Process> out;
  if (env_.use_running) {
    // Their statuses are transient local: wait a moment for every running service's to arrive.
    std::map<std::string, int> seen;
    const auto end = std::chrono::steady_clock::now() + kRunningStatuses;
    while (std::chrono::steady_clock::now() < end && (seen.size() < kServices.size())) {
      seen.clear();
      out.clear();
      for (const auto& [pid, s] : statuses()) {
        if (pid < 0 || s.state() == ::roadcast_msgs::msg::ServiceStatus_Constants::STOPPING) continue;
        const int k = ++seen[s.service()];
        out.push_back({k == 1 ? s.service() : fmt::format("{}#{}", s.service(), k), pid, nullptr});
      }
      std::this_thread::sleep_for(kPollPeriod);
    }
    if (seen.size() < kServices.size()) note = fmt::format("{} of the {} services report on rc/status", seen.size(), kServices.size());
    return out;
  }
  const std::vector<std::string> common = child_common_args();
  for (const std::string& service : kServices) {
    const unsigned copies = service == "trajectory" ? spec.trajectory_workers : 1;
    for (unsigned k = 0; k < copies; ++k) {
      std::vector<std::string> args = common;
      if (copies > 1) {
        const std::string config = fmt::format("{}/case{:02}-trajectory-shard{}.pbtxt", env_.log_dir, index + 1, k);
        std::ofstream(config) << "shard_count: " << copies << "\nshard_index: " << k << "\n";
        args.insert(args.end(), {"--config", config});
      }
      const std::string name = k == 0 ? "roadcast-" + service : fmt::format("roadcast-{}#{}", service, k + 1);
      const std::string log = fmt::format("{}/case{:02}-{}{}.log", env_.log_dir, index + 1, service, copies > 1 ? std::to_string(k) : "");
      auto child = std::make_unique<util::ChildProcess>(env_.service_dir + "/roadcast-" + service, args, log, true);
      const pid_t pid = child->pid();
      out.push_back({name, pid, std::move(child)});
    }
  }
  return out;
}

bool LoadCaseRunner::wait_for_services(unsigned trajectory_workers, std::size_t processes, std::string& note) {
  const auto end = std::chrono::steady_clock::now() + kServicesUp;
  while (std::chrono::steady_clock::now() < end && !runtime::stop_requested()) {
    std::size_t reporting = 0;
    for (const auto& [pid, s] : statuses()) reporting += pid >= 0 && s.state() != ::roadcast_msgs::msg::ServiceStatus_Constants::STOPPING;
    if (trajectory_->matched() >= static_cast<int>(trajectory_workers) && graph_->matched() >= 1 && spectrum_->matched() >= 1 &&
        behavior_->matched() >= 1 && reporting >= processes) {
      return true;
    }
    std::this_thread::sleep_for(kDrainPoll);
  }
  note = fmt::format("the services did not all come up within {} s", kServicesUp.count());
  return false;
}

std::vector<std::string> LoadCaseRunner::child_common_args() const {
  std::vector<std::string> args = {"--domain",       std::to_string(env_.domain),
                                   "--dds-profile",  env_.dds_profile,
                                   "--qos-profile",  env_.qos_profile,
                                   "--topic-naming", core::topic_naming_name(env_.naming),
                                   "--log-level",    "warn"};
  if (env_.security.enabled()) args.insert(args.end(), {"--keystore", env_.security.keystore});
  return args;
}

std::vector<std::string> LoadCaseRunner::replay_args(const LoadCaseSpec& spec, unsigned trajectory_workers,
                                                     const std::string& prefix) const {
  const config::LoadTestConfig& c = env_.config;
  const double scored_s = c.warmup_s() + spec.duration_s;
  std::vector<std::string> args = child_common_args();
  args.insert(args.end(), {"--loop", "--wait-timeout", "30",
                           // graph, every trajectory worker, behavior and this load test read rc/agents
                           "--wait-subscribers", std::to_string(trajectory_workers + 3), "--source-prefix", prefix});
  // Off the scene's pace, stamps stamped at sending would squeeze or stretch the tracks' time:
  // keep the recorded ones, so every stage does its real work (stream 1 needs 1.9 s of track).
  if (spec.rate_hz != kSceneRateHz) args.push_back("--recorded-stamps");
  if (spec.rate_hz > 0) {
    args.insert(args.end(), {"--rate", fmt::format("{:g}", spec.rate_hz / kSceneRateHz), "--max-frames",
                             std::to_string(static_cast<long>(std::ceil(spec.rate_hz * scored_s)))});
  } else {
    args.insert(args.end(), {"--rate", "0", "--max-frames", std::to_string(c.max_frames_flat_out())});
  }
  if (spec.synthetic) {
    args.insert(args.end(), {"--synthetic", "--agents", std::to_string(spec.agents), "--seed", std::to_string(c.seed()), "--duration",
                             fmt::format("{:g}", scored_s)});
  } else {
    args.push_back(spec.path);
  }
  return args;
}

std::vector<report::FloorHop> LoadCaseRunner::measure_floor(const report::LoadCase& c, std::size_t index) {
  std::vector<std::uint64_t> sizes;
  for (const report::TopicLoad& t : c.topics()) {
    if (t.payload_bytes_p50() > 0) sizes.push_back(t.payload_bytes_p50());
  }
  if (sizes.empty()) return {};
  {
    std::lock_guard<std::mutex> lock(mutex_);
    probe_ms_.clear();
    probing_ = true;
    probe_start_ns_ = core::wall_clock_ns();
  }
  std::vector<std::string> args = child_common_args();
  args.insert(args.begin(), "probe");
  args.insert(args.end(),
              {"--count", std::to_string(env_.config.floor_samples()), "--rate", fmt::format("{:g}", env_.config.floor_rate_hz())});
  for (const std::uint64_t s : sizes) args.insert(args.end(), {"--size", std::to_string(s)});
  util::ChildProcess probe(env_.self_path, args, fmt::format("{}/case{:02}-floor.log", env_.log_dir, index + 1), true);
  const double expected_s = static_cast<double>(sizes.size() * env_.config.floor_samples()) / env_.config.floor_rate_hz();
  const auto code = probe.wait(std::chrono::milliseconds(static_cast<long>((expected_s + 40) * 1000)));
  if (!code) probe.stop(2s);
  std::this_thread::sleep_for(200ms);  // the last probes in flight
  std::lock_guard<std::mutex> lock(mutex_);
  probing_ = false;
  std::vector<report::FloorHop> out;
  for (const report::TopicLoad& t : c.topics()) {
    if (t.payload_bytes_p50() == 0) continue;
    report::FloorHop f;
    f.set_topic(t.topic());
    f.set_payload_bytes(t.payload_bytes_p50());
    *f.mutable_latency() = summarize_latency(probe_ms_[probe_payload_bytes(t.payload_bytes_p50())]);
    out.push_back(f);
  }
  return out;
}

report::LoadCase LoadCaseRunner::run(const LoadCaseSpec& spec, std::size_t index, std::size_t total, util::ProgressBar& progress) {
  report::LoadCase out;
  out.set_name(spec.name);
  out.set_scene(spec.synthetic ? "synthetic" : spec.path);
  out.set_rate_hz(spec.rate_hz);
  out.set_trajectory_workers(spec.trajectory_workers);
  out.set_secured(spec.secured);
  const bool from_stamp = spec.rate_hz == kSceneRateHz;
  out.set_latency_from(from_stamp ? "source stamp" : "input arrival");
  CaseRun run = begin_case(spec, index, out);
  if (run.completed) {
    replay_and_watch(run, spec, index, total, progress);
    drain(*run.arrivals);
  }
  score_topics(run, from_stamp, index, out);
  score_services(run, out);
  end_case(run);
  out.set_completed(run.completed);
  out.set_note(run.note);
  if (from_stamp && out.topics_size() > 0) {
    for (const report::FloorHop& f : measure_floor(out, index)) *out.add_floor() = f;
  }
  return out;
}

LoadCaseRunner::CaseRun LoadCaseRunner::begin_case(const LoadCaseSpec& spec, std::size_t index, report::LoadCase& out) {
  CaseRun run;
  run.arrivals = std::make_shared<Arrivals>();
  run.arrivals->prefix = fmt::format("loadtest{:02}-", index + 1);
  {
    std::lock_guard<std::mutex> lock(mutex_);
    current_ = run.arrivals;
    if (!env_.use_running) status_.clear();
  }
  run.processes = start_services(spec, index, run.note);
  // Running services are taken as they are: as many trajectory workers as report.
  run.workers = spec.trajectory_workers;
  if (env_.use_running) {
    run.workers = static_cast<unsigned>(std::count_if(run.processes.begin(), run.processes.end(),
                                                      [](const Process& p) { return p.name.rfind("roadcast-trajectory", 0) == 0; }));
    out.set_trajectory_workers(run.workers);
  }
  run.completed = run.workers > 0 && wait_for_services(run.workers, run.processes.size(), run.note);
  return run;
}

void LoadCaseRunner::replay_and_watch(CaseRun& run, const LoadCaseSpec& spec, std::size_t index, std::size_t total,
                                      util::ProgressBar& progress) {
  const config::LoadTestConfig& c = env_.config;
  const Arrivals& arrivals = *run.arrivals;
  const auto case_start = std::chrono::steady_clock::now();
  const double scored_s = c.warmup_s() + spec.duration_s;
  run.replay = std::make_unique<util::ChildProcess>(env_.replay_path, replay_args(spec, run.workers, arrivals.prefix),
                                                    fmt::format("{}/case{:02}-replay.log", env_.log_dir, index + 1), true);
  run.processes.push_back({"roadcast-replay", run.replay->pid(), nullptr});
  auto snapshot = [&](std::map<pid_t, UsageAt>& into) {
    for (const Process& p : run.processes) {
      if (auto u = read_process_usage(p.pid)) into[p.pid] = {*u, core::wall_clock_ns()};
    }
  };
  bool warm = false;
  while (!runtime::stop_requested()) {
    std::this_thread::sleep_for(kPollPeriod);
    const std::int64_t first = arrivals.first_received_ns.load();
    const double since_first = first > 0 ? seconds_between(first, core::wall_clock_ns()) : 0.0;
    if (!warm && first > 0 && since_first >= c.warmup_s()) {
      snapshot(run.at_warm);
      warm = true;
    }
    if (warm) snapshot(run.at_end);
    const bool replay_done = !run.replay->running();
    const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - case_start).count();
    if (replay_done || (first > 0 && since_first >= scored_s + kScoredTail_s) || elapsed_s > c.case_timeout_s()) {
      if (warm) snapshot(run.at_end);
      if (!replay_done) run.replay->stop(kReplayStop);
      if (replay_done && run.replay->wait(0ms).value_or(0) != 0) {
        run.completed = false;
        run.note = fmt::format("roadcast-replay exited with {}", *run.replay->wait(0ms));
      }
      if (elapsed_s > c.case_timeout_s()) {
        run.completed = false;
        run.note = fmt::format("stopped at the case timeout ({:g} s)", c.case_timeout_s());
      }
      return;
    }
    const double done = std::min(since_first / scored_s, 1.0);
    const auto last = arrivals.agents.last();
    progress.update(static_cast<double>(index) + done, static_cast<double>(total),
                    fmt::format("case {}/{} {}: {} frames sent", index + 1, total, spec.name, last ? *last + 1 : 0),
                    (static_cast<double>(total - index) - done) * (scored_s + kCaseOverhead_s));
  }
}

void LoadCaseRunner::drain(const Arrivals& arrivals) const {
  // Outputs still in flight: until every stage has the last frame whole, or drain_s.
  const double drain_s = env_.config.drain_s();
  const auto drain_end = std::chrono::steady_clock::now() + std::chrono::milliseconds(static_cast<long>(drain_s * 1000));
  while (std::chrono::steady_clock::now() < drain_end) {
    const auto last = arrivals.agents.last();
    bool all = last.has_value();
    for (const FrameArrivals* f : arrivals.outputs()) all = all && f->whole(*last);
    if (all) break;
    std::this_thread::sleep_for(kDrainPoll);
  }
  // One status period more, so that the services' counters include the last frames.
  if (std::chrono::duration<double>(kStatusPeriod).count() < drain_s) std::this_thread::sleep_for(kStatusPeriod);
}

void LoadCaseRunner::score_topics(CaseRun& run, bool from_stamp, std::size_t index, report::LoadCase& out) const {
  // The scored window: the source frames received from the end of the warm-up to the last one.
  const Arrivals& arrivals = *run.arrivals;
  const std::int64_t first_received = arrivals.first_received_ns.load();
  const auto first = arrivals.agents.first_received_from(first_received + core::seconds_to_ns(env_.config.warmup_s()));
  const auto last = arrivals.agents.last();
  if (first_received > 0 && first && last && *last > *first) {
    const double span_s = seconds_between(*arrivals.agents.received_of(*first), *arrivals.agents.received_of(*last));
    // One frame period more than first-to-last, so that a perfect run shows the rate it was sent at.
    const double window_s = span_s * static_cast<double>(*last - *first + 1) / static_cast<double>(*last - *first);
    out.set_frames_sent(*last + 1);
    out.set_send_rate_hz(static_cast<double>(*last - *first + 1) / window_s);
    report::TopicLoad& input = *out.add_topics() = arrivals.agents.score(*first, *last, window_s);
    if (!from_stamp) input.clear_latency();  // recorded stamps: the input's own latency is unknown
    for (const FrameArrivals* f : arrivals.outputs()) {
      *out.add_topics() = f->score(*first, *last, window_s, from_stamp ? nullptr : &arrivals.agents);
    }
    const std::string timeline = fmt::format("{}/case{:02}-frames.csv", env_.log_dir, index + 1);
    std::ofstream(timeline) << frame_timeline_csv(arrivals.topics(), *first, *last);
    if (arrivals.trajectory.duplicates() > 0) {
      run.note += fmt::format(" {} trajectory parts arrived twice.", arrivals.trajectory.duplicates());
    }
  } else if (run.completed) {
    run.completed = false;
    if (run.note.empty()) run.note = "too few frames arrived to score";
  }
  const std::uint64_t frames_seen = arrivals.frames_seen.load();
  if (frames_seen > 0) out.set_agents_mean(static_cast<double>(arrivals.agents_seen.load()) / static_cast<double>(frames_seen));
  out.set_agents_max(static_cast<std::uint32_t>(arrivals.agents_max.load()));
}

void LoadCaseRunner::score_services(const CaseRun& run, report::LoadCase& out) const {
  const auto status = statuses();
  for (const Process& p : run.processes) {
    report::ServiceLoad& s = *out.add_services();
    s.set_service(p.name);
    const auto w = run.at_warm.find(p.pid), e = run.at_end.find(p.pid);
    if (w != run.at_warm.end() && e != run.at_end.end() && e->second.at_ns > w->second.at_ns) {
      const double window_s = seconds_between(w->second.at_ns, e->second.at_ns);
      s.set_cpu_percent(100.0 * (e->second.usage.cpu_s - w->second.usage.cpu_s) / window_s);
      s.set_peak_rss_mb(e->second.usage.peak_rss_mb);
      s.set_rss_growth_mb(e->second.usage.rss_mb - w->second.usage.rss_mb);
      s.set_rss_after_warmup_mb(w->second.usage.rss_mb);
    }
    const auto st = status.find(p.pid);
    if (st == status.end()) continue;
    s.set_frames_in(st->second.frames_in());
    s.set_frames_out(st->second.frames_out());
    s.set_dropped(st->second.dropped());
    std::uint64_t rejected = 0;
    for (const auto& r : st->second.rejected()) rejected += r.count();
    s.set_rejected(rejected);
    s.set_processing_p50_ms(st->second.processing_p50_us() * 1e-3);
    s.set_processing_p99_ms(st->second.processing_p99_us() * 1e-3);
  }
}

void LoadCaseRunner::end_case(CaseRun& run) {
  // Stop what this case started; wait until their endpoints are gone before the next case looks.
  if (run.replay) run.replay->stop(kReplayStop);
  for (Process& p : run.processes) {
    if (p.child) {
      const int code = p.child->stop(kServiceStop);
      if (code != 0) run.note += fmt::format(" {} exited with {}.", p.name, code);
    }
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    current_.reset();
  }
  if (env_.use_running) return;
  const auto end = std::chrono::steady_clock::now() + kEndpointsGone;
  while (std::chrono::steady_clock::now() < end &&
         trajectory_->matched() + graph_->matched() + spectrum_->matched() + behavior_->matched() > 0) {
    std::this_thread::sleep_for(kDrainPoll);
  }
}

}  // namespace roadcast::loadtest

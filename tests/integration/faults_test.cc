// Faults a vehicle stack does to a pipeline, with the services as separate processes: a stage
// killed with SIGKILL and restarted while a source keeps sending, a 30x overload, a consumer that
// never reads, twenty kills in a row and what they leave in /dev/shm, hostile writers against the
// services' and the live view's memory. Each test on its own domain.
#include <sys/stat.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <regex>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/wall_clock.h"
#include "data/synthetic_scene.h"
#include "dds/participant.h"
#include "dds/status_publisher.h"
#include "loadtest/process_usage.h"
#include "roadcast_dds/roadcastPubSubTypes.h"
#include "steps/agent_frame_conversion.h"
#include "util/child_process.h"
#include "util/percentile.h"
#include "util/text_file.h"

namespace roadcast {
namespace {

using util::ChildProcess;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

std::unique_ptr<ChildProcess> start_service(const std::string& name, int domain,
                                            const std::string& profile = ROADCAST_DEFAULT_DDS_PROFILE) {
  return std::make_unique<ChildProcess>(
      ROADCAST_SERVICE_DIR "/roadcast-" + name,
      std::vector<std::string>{"--domain", std::to_string(domain), "--dds-profile", profile, "--log-level", "warn"});
}

// When each sample of a topic arrived, taken on arrival.
class Arrivals {
 public:
  void add() {
    std::lock_guard lock(mutex_);
    times_.push_back(Clock::now());
  }
  // The longest time without a sample within [from, to].
  double longest_gap_s(Clock::time_point from, Clock::time_point to) {
    std::lock_guard lock(mutex_);
    double longest = 0;
    Clock::time_point previous = from;
    for (const auto& t : times_) {
      if (t < from) continue;
      if (t > to) break;
      longest = std::max(longest, std::chrono::duration<double>(t - previous).count());
      previous = t;
    }
    return std::max(longest, std::chrono::duration<double>(to - previous).count());
  }
  std::optional<Clock::time_point> first_after(Clock::time_point t) {
    std::lock_guard lock(mutex_);
    for (const auto& a : times_) {
      if (a > t) return a;
    }
    return std::nullopt;
  }

 private:
  std::mutex mutex_;
  std::vector<Clock::time_point> times_;
};

template <typename T, typename PST>
std::unique_ptr<dds::Reader<T, PST>> arrivals_of(dds::DdsParticipant& p, const std::string& topic, Arrivals& arrivals) {
  auto reader = std::make_unique<dds::Reader<T, PST>>(p, topic);
  auto* r = reader.get();
  reader->on_data([r, &arrivals] {
    T sample;
    while (r->take(sample)) {
      if (sample.source_id().rfind("replay-", 0) == 0) arrivals.add();
    }
  });
  return reader;
}

// Each service killed in turn (SIGKILL) and started again at once, while a replay sends at 10 Hz:
// the stages that do not depend on it keep their outputs with no gap longer than two frame
// periods, and the restarted one forecasts again within 1 s of its start.
TEST(Faults, AKilledStageRestartsWithin1sAndTheOthersNeverStop) {
  const int domain = 85;
  const std::vector<std::string> stages = {"graph", "trajectory", "spectral", "behavior"};
  const std::map<std::string, std::string> topic_of = {{"graph", core::kGraphTopic},
                                                       {"trajectory", core::kTrajectoryForecastTopic},
                                                       {"spectral", core::kSpectrumForecastTopic},
                                                       {"behavior", core::kBehaviorTopic}};
  // Which outputs go on while a stage is down: those not downstream of it.
  const std::map<std::string, std::vector<std::string>> unaffected = {{"graph", {"trajectory"}},
                                                                      {"trajectory", {"graph", "spectral", "behavior"}},
                                                                      {"spectral", {"graph", "trajectory"}},
                                                                      {"behavior", {"graph", "trajectory", "spectral"}}};
  std::map<std::string, Arrivals> arrivals;  // before the readers: it outlives their callbacks
  for (const auto& s : stages) arrivals[s];
  std::map<std::string, std::unique_ptr<ChildProcess>> services;
  for (const auto& s : stages) services[s] = start_service(s, domain);
  dds::DdsParticipant p(domain, ROADCAST_DEFAULT_DDS_PROFILE);
  using namespace ::roadcast_msgs::msg;
  auto graph = arrivals_of<TrafficGraph, TrafficGraphPubSubType>(p, core::kGraphTopic, arrivals["graph"]);
  auto trajectory =
      arrivals_of<TrajectoryForecast, TrajectoryForecastPubSubType>(p, core::kTrajectoryForecastTopic, arrivals["trajectory"]);
  auto spectral = arrivals_of<SpectrumForecast, SpectrumForecastPubSubType>(p, core::kSpectrumForecastTopic, arrivals["spectral"]);
  auto behavior = arrivals_of<BehaviorForecast, BehaviorForecastPubSubType>(p, core::kBehaviorTopic, arrivals["behavior"]);
  ChildProcess replay(ROADCAST_REPLAY_TOOL, {"--domain", std::to_string(domain), "--synthetic", "--agents", "60", "--duration", "60",
                                             "--loop", "--source-prefix", "replay-", "--log-level", "warn"});
  // Everything flowing first.
  const auto flowing_by = Clock::now() + 30s;
  bool flowing = false;
  while (!flowing && Clock::now() < flowing_by) {
    std::this_thread::sleep_for(200ms);
    const auto now = Clock::now();
    flowing = true;
    for (const auto& s : stages) flowing = flowing && arrivals[s].longest_gap_s(now - 1s, now) < 0.3;
  }
  ASSERT_TRUE(flowing) << "the pipeline never ran";
  std::this_thread::sleep_for(1s);
  for (const auto& killed : stages) {
    const auto kill_at = Clock::now();
    services[killed]->signal(SIGKILL);
    services[killed]->wait(5s);
    const auto restart_at = Clock::now();
    services[killed] = start_service(killed, domain);
    std::this_thread::sleep_for(3s);
    const auto back = arrivals[killed].first_after(restart_at);
    ASSERT_TRUE(back) << "roadcast-" << killed << " never forecast again";
    const double back_s = std::chrono::duration<double>(*back - restart_at).count();
    EXPECT_LT(back_s, 1.0) << "roadcast-" << killed << " forecast again " << back_s << " s after its start";
    std::cout << "[ measured ] kill -9 roadcast-" << killed << ": its first output " << back_s << " s after its restart;";
    for (const auto& other : unaffected.at(killed)) {
      const double gap = arrivals[other].longest_gap_s(kill_at - 500ms, restart_at + 3s);
      EXPECT_LE(gap, 0.2) << "rc/" << other << " stopped for " << gap << " s while roadcast-" << killed << " was down";
      std::cout << " longest gap on " << topic_of.at(other) << " " << gap << " s;";
    }
    std::cout << "\n";
  }
}

// A source of synthetic frames with 270 agents, stamped with the wall clock as they are sent, and
// the latency of each forecast of it from that stamp, measured by a prompt consumer (on arrival).
class PacedSource {
 public:
  PacedSource(dds::DdsParticipant& p, int agents) : writer_(p, core::kAgentsTopic) {
    config::SyntheticConfig c;
    c.set_agents(agents);
    c.set_duration_s(20);
    c.set_warmup_s(5);
    scene_ = data::generate_synthetic_scene(c).scene;
  }
  bool matched(int n) { return dds::wait_for_matched(writer_, n, 30s); }
  // Sends at rate_hz for `seconds`, its stamps 100 ms apart whatever the rate (the scene's time).
  void send(double rate_hz, std::chrono::duration<double> seconds) {
    const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / rate_hz));
    const auto end = Clock::now() + std::chrono::duration_cast<Clock::duration>(seconds);
    auto next = Clock::now();
    while (Clock::now() < end) {
      ::roadcast_msgs::msg::AgentFrame f = steps::to_agent_frame("replay-paced", scene_.frames[sequence_ % scene_.frames.size()]);
      f.stamp_ns(core::wall_clock_ns());
      f.sequence_number(sequence_++);
      writer_.write(f);
      next += period;
      std::this_thread::sleep_until(next);
    }
  }

 private:
  dds::Writer<::roadcast_msgs::msg::AgentFrame, ::roadcast_msgs::msg::AgentFramePubSubType> writer_;
  core::Scene scene_;
  std::uint64_t sequence_ = 0;
};

// (receipt time, latency ms) of every forecast of the paced source.
class Latencies {
 public:
  void add(std::int64_t stamp_ns) {
    std::lock_guard lock(mutex_);
    samples_.emplace_back(Clock::now(), static_cast<double>(core::wall_clock_ns() - stamp_ns) * 1e-6);
  }
  std::size_t count() {
    std::lock_guard lock(mutex_);
    return samples_.size();
  }
  std::vector<std::pair<Clock::time_point, double>> between(Clock::time_point from, Clock::time_point to) {
    std::lock_guard lock(mutex_);
    std::vector<std::pair<Clock::time_point, double>> out;
    for (const auto& s : samples_) {
      if (s.first >= from && s.first <= to) out.push_back(s);
    }
    return out;
  }

 private:
  std::mutex mutex_;
  std::vector<std::pair<Clock::time_point, double>> samples_;
};

using ForecastReader = dds::Reader<::roadcast_msgs::msg::TrajectoryForecast, ::roadcast_msgs::msg::TrajectoryForecastPubSubType>;

// The paced source's trajectory forecasts into `latencies`, on arrival.
void measure_paced_forecasts(ForecastReader& reader, Latencies& latencies) {
  reader.on_data([&reader, &latencies] {
    ::roadcast_msgs::msg::TrajectoryForecast f;
    while (reader.take(f)) {
      if (f.source_id() == "replay-paced") latencies.add(f.stamp_ns());
    }
  });
}

// A window without forecasts fails the test: read as 0 ms it would pass every latency bound.
double percentile_ms(const std::vector<std::pair<Clock::time_point, double>>& s, double fraction) {
  if (s.empty()) {
    ADD_FAILURE() << "no forecast in the window measured: the service is gone or never answered";
    return std::numeric_limits<double>::infinity();
  }
  std::vector<double> v;
  for (const auto& x : s) v.push_back(x.second);
  return util::nearest_rank(v, fraction);
}
double p50_ms(const std::vector<std::pair<Clock::time_point, double>>& s) { return percentile_ms(s, 0.5); }
double p90_ms(const std::vector<std::pair<Clock::time_point, double>>& s) { return percentile_ms(s, 0.9); }
double p99_ms(const std::vector<std::pair<Clock::time_point, double>>& s) { return percentile_ms(s, 0.99); }

// A process that is gone has no memory: read as 0 MB it would pass every bound, so it fails the test.
loadtest::ProcessUsage usage_of(ChildProcess& c) {
  std::optional<loadtest::ProcessUsage> u;
  if (c.running()) u = loadtest::read_process_usage(c.pid());
  if (!u) throw std::runtime_error("process " + std::to_string(c.pid()) + " is not running");
  return *u;
}
double rss_mb(ChildProcess& c) { return usage_of(c).rss_mb; }

// Thirty times the rate for 5 s (270 agents at 300 Hz: at 10x, 100 Hz, two cores still keep up),
// then back to 10 Hz: each stage keeps only its newest few frames, so the forecasts' latency is back at its
// normal p90 within 2 s of the overload's end, and no service's memory grew by it.
TEST(Faults, AfterAnOverloadLatencyRecoversWithin2sAndMemoryStaysFlat) {
  const int domain = 87;
  std::map<std::string, std::unique_ptr<ChildProcess>> services;
  for (const char* s : {"graph", "trajectory", "spectral", "behavior"}) services[s] = start_service(s, domain);
  Latencies latencies;  // before the reader: it outlives its callbacks
  dds::DdsParticipant p(domain, ROADCAST_DEFAULT_DDS_PROFILE);
  ForecastReader reader(p, core::kTrajectoryForecastTopic);
  measure_paced_forecasts(reader, latencies);
  PacedSource source(p, 270);
  ASSERT_TRUE(source.matched(2));
  source.send(10, 4s);  // warm-up: discovery, the models' first frames
  const auto normal_from = Clock::now();
  source.send(10, 5s);
  const auto normal_to = Clock::now();
  std::map<std::string, double> rss_before;
  for (const auto& [name, c] : services) rss_before[name] = rss_mb(*c);
  source.send(300, 5s);
  const auto overload_end = Clock::now();
  source.send(10, 5s);
  const auto end = Clock::now();
  std::this_thread::sleep_for(300ms);
  // The tail as p90: the p99 of the 30 to 50 frames of a window is its slowest one, which this
  // shared machine's other work decides (with six modes, a 2 MB forecast a frame, the slowest of
  // 50 normal frames ran from 15 to 28 ms over four runs).
  const double normal_p90 = p90_ms(latencies.between(normal_from, normal_to));
  const double during_p90 = p90_ms(latencies.between(normal_to, overload_end));
  // Recovered: the p90 of what comes from 2 s after the overload on is the normal one again (and
  // a few ms of this shared machine's noise); and when the first 1 s window after it got there.
  const double bound_ms = std::max(normal_p90 * 1.5, normal_p90 + 5.0);
  const double after_p90 = p90_ms(latencies.between(overload_end + 2s, end));
  EXPECT_LE(after_p90, bound_ms) << "latency p90 from 2 s after the overload";
  double recovery_s = 99;
  for (auto t = overload_end; t + 1s <= end; t += 100ms) {
    const auto window = latencies.between(t, t + 1s);
    if (!window.empty() && p90_ms(window) <= bound_ms) {
      recovery_s = std::chrono::duration<double>(t - overload_end).count();
      break;
    }
  }
  EXPECT_LT(recovery_s, 2.0);
  for (const auto& [name, c] : services) {
    const double grown = rss_mb(*c) - rss_before[name];
    EXPECT_LT(grown, std::max(10.0, 0.1 * rss_before[name])) << "roadcast-" << name << " grew by " << grown << " MB";
  }
  std::cout << "[ measured ] trajectory forecast latency p90: normal " << normal_p90 << " ms, under 30x overload " << during_p90
            << " ms; a 1 s window's p90 back within " << bound_ms << " ms " << recovery_s << " s after it, p90 " << after_p90
            << " ms from 2 s after it on; RSS";
  for (const auto& [name, c] : services) std::cout << " " << name << " " << rss_before[name] << " -> " << rss_mb(*c) << " MB";
  std::cout << "\n";
}

// A consumer that subscribes and never reads (reliable, keep all, a small history) beside a
// prompt one: the service neither slows nor blocks, and the prompt consumer loses nothing.
TEST(Faults, AConsumerThatNeverReadsSlowsNoService) {
  const int domain = 88;
  auto service = start_service("trajectory", domain);
  Latencies latencies;  // before the reader: it outlives its callbacks
  dds::DdsParticipant p(domain, ROADCAST_DEFAULT_DDS_PROFILE);
  ForecastReader reader(p, core::kTrajectoryForecastTopic);
  measure_paced_forecasts(reader, latencies);
  PacedSource source(p, 270);
  ASSERT_TRUE(source.matched(1));
  source.send(10, 4s);
  const auto alone_from = Clock::now();
  source.send(10, 5s);
  const auto alone_to = Clock::now();
  // In another process, as a real consumer would be: the worst kind, reliable and keeping all
  // up to 8 samples, then refusing every further one.
  ChildProcess never_reads(ROADCAST_LOADTEST_TOOL, {"stall", core::kTrajectoryForecastTopic, "--domain", std::to_string(domain),
                                                    "--keep-all", "8", "--log-level", "warn"});
  std::this_thread::sleep_for(2s);
  const std::size_t before = latencies.count();
  const auto stalled_from = Clock::now();
  source.send(10, 8s);
  const auto stalled_to = Clock::now();
  std::this_thread::sleep_for(500ms);
  // The median: p99 of 80 frames is their slowest one, which the shared 2-core machine decides
  // more than this consumer does. A blocked or throttled writer costs hundreds of ms and frames;
  // the bound leaves the few ms a slow spell of the machine moves a median by (alone 5.0 to 8.5 ms,
  // beside it 5.1 to 13.4 ms over five runs), as the overload test's recovery bound does.
  const double alone = p50_ms(latencies.between(alone_from, alone_to));
  const double stalled = p50_ms(latencies.between(stalled_from + 1s, stalled_to));
  EXPECT_LT(stalled, std::max(1.5 * alone, alone + 5.0)) << "p50 " << alone << " ms alone, " << stalled << " ms beside it";
  const std::size_t received = latencies.count() - before;
  EXPECT_GE(received, 78u) << "every forecast of the 8 s (80 frames) reached the prompt consumer";
  std::cout << "[ measured ] trajectory forecast latency p50 " << alone << " ms alone, " << stalled << " ms (p99 "
            << p99_ms(latencies.between(alone_from, alone_to)) << " and " << p99_ms(latencies.between(stalled_from + 1s, stalled_to))
            << " ms) beside a consumer that never reads; " << received << " of 80 forecasts received\n";
}

// A hostile writer, in two acts: 100,000 source ids in 20 s (5,000 frames/s, each a source of its
// own with two new agents), then one source sending 10,000 new agent ids a second for 10 s with
// its stamps creeping 1 us a frame (so that nothing is ever old enough to forget by time). The
// services' state stays at its caps (64 sources, 20,000 agents a source) and their memory stops
// growing once there.
TEST(Faults, AHostileWriterCannotGrowAServicesMemory) {
  const int domain = 89;
  std::map<std::string, std::unique_ptr<ChildProcess>> services;
  for (const char* s : {"graph", "trajectory"}) services[s] = start_service(s, domain);
  dds::DdsParticipant p(domain, ROADCAST_DEFAULT_DDS_PROFILE);
  dds::Writer<::roadcast_msgs::msg::AgentFrame, ::roadcast_msgs::msg::AgentFramePubSubType> writer(p, core::kAgentsTopic);
  dds::Reader<::roadcast_msgs::msg::ServiceStatus, ::roadcast_msgs::msg::ServiceStatusPubSubType> status(p, core::kStatusTopic);
  ASSERT_TRUE(dds::wait_for_matched(writer, 2, 30s));
  auto agent = [](std::uint64_t id) {
    ::roadcast_msgs::msg::Agent a;
    a.id(id);
    a.x_m(static_cast<double>(id % 1000) * 20.0);
    a.y_m(static_cast<double>(id / 1000 % 1000) * 20.0);
    a.length_m(4.5);
    a.width_m(1.8);
    return a;
  };
  auto rss = [&] {
    std::map<std::string, double> out;
    for (const auto& [name, c] : services) out[name] = rss_mb(*c);
    return out;
  };
  const auto at_start = rss();
  auto next = Clock::now();
  for (std::uint64_t k = 0; k < 100'000; ++k) {
    ::roadcast_msgs::msg::AgentFrame f;
    f.source_id("hostile-" + std::to_string(k));
    f.stamp_ns(1);
    f.sequence_number(0);
    f.agents().push_back(agent(2 * k));
    f.agents().push_back(agent(2 * k + 1));
    writer.write(f);
    next += 200us;
    std::this_thread::sleep_until(next);
  }
  std::this_thread::sleep_for(1s);
  const auto after_sources = rss();
  std::map<std::string, double> at_cap, at_end;
  std::uint64_t id = 10'000'000;
  next = Clock::now();
  for (std::uint64_t k = 0; k < 1000; ++k) {  // 100 frames/s for 10 s, 100 new agents each
    ::roadcast_msgs::msg::AgentFrame f;
    f.source_id("creeping");
    f.stamp_ns(static_cast<std::int64_t>(k) * 1000);
    f.sequence_number(k);
    for (int j = 0; j < 100; ++j) f.agents().push_back(agent(id++));
    writer.write(f);
    if (k == 400) at_cap = rss();  // 40,000 agents sent: past the 20,000 cap
    next += 10ms;
    std::this_thread::sleep_until(next);
  }
  std::this_thread::sleep_for(1s);
  at_end = rss();
  ::roadcast_msgs::msg::ServiceStatus st, graph_status;
  const auto until = Clock::now() + 5s;
  while (Clock::now() < until) {
    status.wait(100ms);
    while (status.take(st)) {
      if (st.service() == "roadcast-graph") graph_status = st;
    }
    if (graph_status.frames_in() >= 101'000) break;
  }
  ASSERT_EQ(graph_status.service(), "roadcast-graph") << "no status of the graph service came: its counts below would read 0";
  EXPECT_GE(graph_status.frames_in(), 100'000u);
  EXPECT_LE(graph_status.sources(), 64u);
  EXPECT_LE(graph_status.tracked_agents(), 20'000u + 64u * 2u);
  for (auto& [name, c] : services) EXPECT_TRUE(c->running()) << "roadcast-" << name << " died under the hostile writer";
  for (const auto& [name, mb] : at_end) {
    EXPECT_LT(after_sources.at(name) - at_start.at(name), 30.0) << "roadcast-" << name << " under 100,000 source ids";
    EXPECT_LT(mb - at_cap.at(name), 5.0) << "roadcast-" << name << " grew past the agent cap";
    std::cout << "[ measured ] roadcast-" << name << " RSS " << at_start.at(name) << " MB at start, " << after_sources.at(name)
              << " MB after 100,000 source ids, " << at_cap.at(name) << " MB at the agent cap, " << mb
              << " MB after 100,000 new agent ids\n";
  }
  std::cout << "[ measured ] roadcast-graph holds " << graph_status.sources() << " sources, " << graph_status.tracked_agents()
            << " agents\n";
}

// The shared-memory segments a participant holds: those whose lock file it holds with flock
// (/proc/locks names the holder's pid and the file's inode).
std::set<std::string> segments_held_by(pid_t pid) {
  std::set<unsigned long> inodes;
  std::ifstream locks("/proc/locks");
  std::string line;
  while (std::getline(locks, line)) {
    std::istringstream in(line);
    std::string id, type, advisory, mode, holder, device;
    in >> id >> type >> advisory >> mode >> holder >> device;
    if (type != "FLOCK" || holder != std::to_string(pid)) continue;
    const auto colon = device.rfind(':');
    inodes.insert(std::stoul(device.substr(colon + 1)));
  }
  std::set<std::string> held;
  for (const auto& entry : std::filesystem::directory_iterator("/dev/shm")) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("fastrtps_", 0) != 0 || name.size() < 3 || name.substr(name.size() - 3) != "_el") continue;
    struct stat st {};
    if (stat(entry.path().c_str(), &st) == 0 && inodes.count(st.st_ino)) held.insert(name.substr(0, name.size() - 3));
  }
  return held;
}

// Twenty times, on the shared-memory profile: roadcast-graph killed with SIGKILL, then started
// again. Each start removes what the killed one left in /dev/shm (its lock no longer held), and
// only that: the files of live participants (this test's own) stay.
TEST(Faults, KillRestartCyclesLeaveNoSharedMemoryBehind) {
  const int domain = 86;
  const std::string shm = ROADCAST_SOURCE_DIR "/deploy/dds/roadcast-shm.xml";
  dds::DdsParticipant p(domain, shm);
  dds::Reader<::roadcast_msgs::msg::ServiceStatus, ::roadcast_msgs::msg::ServiceStatusPubSubType> status(p, core::kStatusTopic);
  const std::set<std::string> mine = segments_held_by(getpid());
  ASSERT_FALSE(mine.empty()) << "this test's own participant holds a segment";
  std::set<std::string> left_by_the_dead;
  for (int cycle = 0; cycle < 20; ++cycle) {
    auto service = start_service("graph", domain, shm);
    // Up: its participant holds its segments (and it has cleaned what its predecessor left).
    std::set<std::string> held;
    for (int i = 0; i < 400 && held.empty(); ++i) {
      std::this_thread::sleep_for(10ms);
      held = segments_held_by(service->pid());
    }
    ASSERT_FALSE(held.empty()) << "cycle " << cycle << ": the service never opened its shared memory";
    // Each of the dead one's files gone, or the new one's: it may be given its predecessor's port,
    // whose name is its own then (it opens its ports as it comes up, so it is given a second).
    std::set<std::string> still_there;
    std::this_thread::sleep_for(100ms);
    for (int i = 0; i < 20; ++i) {
      std::this_thread::sleep_for(100ms);
      held = segments_held_by(service->pid());
      still_there.clear();
      for (const auto& dead : left_by_the_dead) {
        if (!held.count(dead) && std::filesystem::exists("/dev/shm/" + dead)) still_there.insert(dead);
      }
      if (still_there.empty()) break;
    }
    for (const auto& dead : still_there) ADD_FAILURE() << "cycle " << cycle << ": " << dead << " is still there";
    left_by_the_dead = held;
    service->signal(SIGKILL);
    service->wait(5s);
    for (const auto& dead : held) EXPECT_TRUE(std::filesystem::exists("/dev/shm/" + dead)) << "a kill leaves its files";
  }
  auto last = start_service("graph", domain, shm);
  std::this_thread::sleep_for(1s);
  const std::set<std::string> last_holds = segments_held_by(last->pid());
  for (const auto& dead : left_by_the_dead) {
    if (!last_holds.count(dead)) {
      EXPECT_FALSE(std::filesystem::exists("/dev/shm/" + dead)) << dead;
    }
  }
  for (const auto& live : mine) EXPECT_TRUE(std::filesystem::exists("/dev/shm/" + live)) << "a live participant's " << live;
  last->signal(SIGTERM);
  EXPECT_EQ(last->wait(5s), 0);
}

// This test's end of a graph service: a writer of rc/agents, the graphs of the source "legal"
// counted as they come, and the service's statuses.
class GraphServiceClient {
 public:
  explicit GraphServiceClient(int domain) : p_(domain, ROADCAST_DEFAULT_DDS_PROFILE) {
    graphs_.on_data([this] {
      ::roadcast_msgs::msg::TrafficGraph g;
      while (graphs_.take(g)) legal_graphs_ += g.source_id() == "legal";
    });
  }
  // Whether the service's reader matched within 30 s.
  bool matched() { return dds::wait_for_matched(writer_, 1, 30s); }
  void write(::roadcast_msgs::msg::AgentFrame& frame) { writer_.write(frame); }
  int legal_graphs() const { return legal_graphs_.load(); }
  // The latest status of roadcast-graph to come within 5 s; of no service when none came.
  ::roadcast_msgs::msg::ServiceStatus last_status() {
    ::roadcast_msgs::msg::ServiceStatus st, last;
    for (const auto until = Clock::now() + 5s; Clock::now() < until && last.service().empty();) {
      status_.wait(100ms);
      while (status_.take(st)) {
        if (st.service() == "roadcast-graph") last = st;
      }
    }
    return last;
  }
  // The count of that reason (or event) on the status.
  static std::uint64_t rejected(const ::roadcast_msgs::msg::ServiceStatus& st, const std::string& reason) {
    std::uint64_t n = 0;
    for (const auto& r : st.rejected()) n += r.reason() == reason ? r.count() : 0;
    return n;
  }
  static std::uint64_t event(const ::roadcast_msgs::msg::ServiceStatus& st, const std::string& name) {
    std::uint64_t n = 0;
    for (const auto& e : st.events()) n += e.event() == name ? e.count() : 0;
    return n;
  }

 private:
  dds::DdsParticipant p_;
  std::atomic<int> legal_graphs_ = 0;
  dds::Reader<::roadcast_msgs::msg::TrafficGraph, ::roadcast_msgs::msg::TrafficGraphPubSubType> graphs_{p_, core::kGraphTopic};
  dds::Reader<::roadcast_msgs::msg::ServiceStatus, ::roadcast_msgs::msg::ServiceStatusPubSubType> status_{p_, core::kStatusTopic};
  dds::Writer<::roadcast_msgs::msg::AgentFrame, ::roadcast_msgs::msg::AgentFramePubSubType> writer_{p_, core::kAgentsTopic};
};

// Eight sources of 5,000 agents each (the frame limit), every frame grouping each agent with two it
// has not met so that their neighbour memories would fill, against a graph service whose process
// budget is 20,000 agents; a legal source of 20 agents at 10 Hz beside them. Without the budget
// the service would hold 40,000 agents (120 MB at bench_graph's 3.0 KB an agent); with it, at most
// the budget (big sources let go, the small legal one never), and the legal source is served all
// along.
TEST(Faults, ManyFullSourcesStayWithinTheProcessBudgetOfAgents) {
  const int domain = 98;
  const std::filesystem::path work = std::filesystem::temp_directory_path() / ("roadcast-budget-" + std::to_string(::getpid()));
  std::filesystem::create_directories(work);
  util::write_text_file((work / "graph.pbtxt").string(), "sources { max_tracked_agents_total: 20000 }\n");
  ChildProcess graph(ROADCAST_SERVICE_DIR "/roadcast-graph",
                     {"--domain", std::to_string(domain), "--dds-profile", ROADCAST_DEFAULT_DDS_PROFILE, "--config",
                      (work / "graph.pbtxt").string(), "--log-level", "warn"});
  GraphServiceClient client(domain);
  using namespace ::roadcast_msgs::msg;
  ASSERT_TRUE(client.matched());
  constexpr int kHostile = 8, kAgents = 5000, kTicks = 140;
  auto frame = [](const std::string& id, int k, int agents, long long stride) {
    AgentFrame f;
    f.source_id(id);
    f.stamp_ns(100'000'000LL * (k + 1));
    f.sequence_number(static_cast<std::uint64_t>(k));
    for (int g = 0; g < agents; ++g) {
      Agent a;
      a.id(static_cast<std::uint64_t>((g * stride) % agents + 1));
      a.x_m(100.0 * (g / 3));
      a.y_m(2.0 * (g % 3));
      a.length_m(4.5);
      a.width_m(1.8);
      f.agents().push_back(a);
    }
    return f;
  };
  const double start_mb = rss_mb(graph);
  auto next = Clock::now();
  for (int k = 0; k < kTicks; ++k) {
    AgentFrame legal = frame("legal", k, 20, 1);
    client.write(legal);
    for (int s = 0; s < kHostile; ++s) {
      AgentFrame f = frame("full-" + std::to_string(s), k, kAgents, 1 + (k * 37) % (kAgents - 1));
      client.write(f);
    }
    next += 100ms;
    std::this_thread::sleep_until(next);
  }
  std::this_thread::sleep_for(1s);
  const loadtest::ProcessUsage usage = usage_of(graph);
  const ServiceStatus last = client.last_status();
  std::filesystem::remove_all(work);
  ASSERT_EQ(last.service(), "roadcast-graph") << "no status of the graph service came: its counts below would read 0";
  EXPECT_TRUE(graph.running());
  const std::uint64_t evicted = GraphServiceClient::event(last, "source_evicted_budget");
  EXPECT_LE(last.tracked_agents(), 20'000u);
  EXPECT_GE(evicted, 1u);
  EXPECT_GE(client.legal_graphs(), kTicks * 9 / 10) << "the legal source lost its 10 Hz";
  EXPECT_LT(usage.rss_mb - start_mb, 80.0) << "40,000 agents would be 120 MB";
  std::cout << "[ measured ] roadcast-graph RSS " << start_mb << " MB at start, " << usage.rss_mb << " MB after " << kTicks << " frames of "
            << kHostile << " sources of " << kAgents << " agents (peak " << usage.peak_rss_mb << " MB); holds " << last.sources()
            << " sources, " << last.tracked_agents() << " agents; " << evicted << " sources let go; legal source " << client.legal_graphs()
            << " of " << kTicks << " graphs\n";
}

// One rc/agents sample of 2.5 million agents (200 MB) from a raw writer, between legal frames of a
// source at 10 Hz. Fast DDS assembles a fragmented sample in the reader's history before anything
// of RoadCast sees it: without a byte limit the graph service's peak memory went from 22 to 594 MB
// for it (then it was refused, too_many_agents). With the reader's limit (rc/agents: 8 MB in the
// shipped QoS profiles) Fast DDS drops it at its first fragment: the service never holds it, counts
// it (oversized_sample) and goes on serving the legal source.
TEST(Faults, ASampleOverItsTopicsLimitIsDroppedBeforeItIsAssembled) {
  const int domain = 3;
  auto graph = start_service("graph", domain);
  GraphServiceClient client(domain);
  using namespace ::roadcast_msgs::msg;
  ASSERT_TRUE(client.matched());
  auto frame = [](const std::string& id, std::uint64_t k, int agents) {
    AgentFrame f;
    f.source_id(id);
    f.stamp_ns(100'000'000LL * static_cast<long long>(k + 1));
    f.sequence_number(k);
    f.agents().resize(static_cast<std::size_t>(agents));
    for (int g = 0; g < agents; ++g) {
      Agent& a = f.agents()[static_cast<std::size_t>(g)];
      a.id(static_cast<std::uint64_t>(g + 1));
      a.x_m(10.0 * (g % 1000));
      a.y_m(10.0 * (g / 1000));
      a.length_m(4.5);
      a.width_m(1.8);
    }
    return f;
  };
  constexpr int kLegalFrames = 40;
  auto next = Clock::now();
  for (std::uint64_t k = 0; k < 10; ++k) {
    AgentFrame f = frame("legal", k, 20);
    client.write(f);
    next += 100ms;
    std::this_thread::sleep_until(next);
  }
  const double peak_before_mb = usage_of(*graph).peak_rss_mb;
  {
    AgentFrame huge = frame("huge", 0, 2'500'000);
    client.write(huge);
  }
  next = Clock::now();
  for (std::uint64_t k = 10; k < kLegalFrames; ++k) {
    AgentFrame f = frame("legal", k, 20);
    client.write(f);
    next += 100ms;
    std::this_thread::sleep_until(next);
  }
  std::this_thread::sleep_for(1s);
  const loadtest::ProcessUsage usage = usage_of(*graph);
  const ServiceStatus last = client.last_status();
  ASSERT_EQ(last.service(), "roadcast-graph") << "no status of the graph service came: its counts below would read 0";
  EXPECT_TRUE(graph->running());
  const std::uint64_t oversized = GraphServiceClient::rejected(last, "oversized_sample");
  const std::uint64_t too_many = GraphServiceClient::rejected(last, "too_many_agents");
  EXPECT_EQ(oversized, 1u) << "the 200 MB sample is counted as dropped by the reader's limit";
  EXPECT_EQ(too_many, 0u) << "the 200 MB sample reached the service whole";
  EXPECT_LT(usage.peak_rss_mb - peak_before_mb, 50.0) << "the 200 MB sample was assembled in the service's memory";
  EXPECT_GE(client.legal_graphs(), kLegalFrames * 9 / 10) << "the legal source was not served beside it";
  std::cout << "[ measured ] roadcast-graph peak RSS " << peak_before_mb << " MB before a 200 MB rc/agents sample, " << usage.peak_rss_mb
            << " MB after; " << oversized << " counted oversized_sample; legal source " << client.legal_graphs() << " of " << kLegalFrames
            << " graphs\n";
}

// Waits up to `timeout` for `pattern` in the file; returns its first submatch ("" on timeout).
std::string wait_for_line(const std::filesystem::path& path, const std::regex& pattern, std::chrono::seconds timeout) {
  const auto until = Clock::now() + timeout;
  std::smatch m;
  while (Clock::now() < until) {
    const std::string text = util::read_text_file(path.string());
    if (std::regex_search(text, m, pattern)) return m.size() > 1 ? m[1].str() : m[0].str();
    std::this_thread::sleep_for(50ms);
  }
  return "";
}

// roadcast-view fed 500-agent frames whose source ids are 200 KB long, each frame from a new
// source, while Foxglove's own client watches the scene: each id would be copied into its pending
// frame and into every entity of a SceneUpdate (ten such frames held 748 MB before the view refused
// them). They are refused as the services refuse them, before anything of them is kept; a legal
// source beside them is shown all along, and the view's peak memory stays near its start.
TEST(Faults, HostileSourceIdsCannotGrowTheViewsMemory) {
  if (!std::filesystem::exists(ROADCAST_SOURCE_DIR "/tests/node/node_modules/@foxglove/ws-protocol")) {
    GTEST_SKIP() << "the npm clients are not installed: tools/setup-deps.sh puts them in tests/node/node_modules";
  }
  const int domain = 90;
  const std::filesystem::path work = std::filesystem::temp_directory_path() / ("roadcast-view-faults-" + std::to_string(::getpid()));
  std::filesystem::create_directories(work);
  ChildProcess view(
      ROADCAST_VIEW_TOOL,
      {"--domain", std::to_string(domain), "--dds-profile", ROADCAST_DEFAULT_DDS_PROFILE, "--port", "0", "--log-level", "info"},
      work / "view.log", true);
  const std::string port = wait_for_line(work / "view.log", std::regex(R"(http://127\.0\.0\.1:(\d+)/)"), 20s);
  ASSERT_FALSE(port.empty()) << util::read_text_file((work / "view.log").string());
  ChildProcess watcher(
      "/usr/bin/env",
      {"node", ROADCAST_SOURCE_DIR "/tests/node/view_watch.js", "ws://127.0.0.1:" + port, "15", (work / "watch.json").string()},
      work / "watch.log", true);
  ASSERT_FALSE(wait_for_line(work / "watch.log", std::regex("subscribed"), 20s).empty())
      << util::read_text_file((work / "watch.log").string());

  dds::DdsParticipant p(domain, ROADCAST_DEFAULT_DDS_PROFILE);
  dds::Writer<::roadcast_msgs::msg::AgentFrame, ::roadcast_msgs::msg::AgentFramePubSubType> writer(p, core::kAgentsTopic);
  ASSERT_TRUE(dds::wait_for_matched(writer, 1, 30s));
  auto frame = [](const std::string& source_id, std::uint64_t sequence, int agents) {
    ::roadcast_msgs::msg::AgentFrame f;
    f.source_id(source_id);
    f.stamp_ns(core::wall_clock_ns());
    f.sequence_number(sequence);
    for (int i = 0; i < agents; ++i) {
      ::roadcast_msgs::msg::Agent a;
      a.id(static_cast<std::uint64_t>(i) + 1);
      a.x_m(20.0 * (i % 50));
      a.y_m(20.0 * (i / 50));
      a.length_m(4.5);
      a.width_m(1.8);
      f.agents().push_back(a);
    }
    return f;
  };
  const double peak_at_start_mb = usage_of(view).peak_rss_mb;
  constexpr int kHostileFrames = 20;
  auto next = Clock::now();
  for (int k = 0; k < 30; ++k) {  // 10 Hz: a legal frame each time, a hostile one beside the first 20
    auto legal = frame("legal", static_cast<std::uint64_t>(k), 20);
    writer.write(legal);
    if (k < kHostileFrames) {
      auto hostile = frame(std::string(200'000, static_cast<char>('a' + k % 26)) + std::to_string(k), 0, 500);
      writer.write(hostile);
    }
    next += 100ms;
    std::this_thread::sleep_until(next);
  }
  std::this_thread::sleep_for(1s);
  const loadtest::ProcessUsage usage = usage_of(view);
  ASSERT_EQ(watcher.wait(30s), 0) << util::read_text_file((work / "watch.log").string());
  view.signal(SIGTERM);
  EXPECT_EQ(view.wait(10s), 0);
  const nlohmann::json watched = nlohmann::json::parse(util::read_text_file((work / "watch.json").string()));
  const std::string log = util::read_text_file((work / "view.log").string());
  std::filesystem::remove_all(work);

  EXPECT_GE(watched["scenes_by_source"].value("legal", 0), 25) << watched.dump();
  EXPECT_EQ(watched["scenes_by_source"].size(), 1u) << "only the legal source is shown: " << watched.dump().substr(0, 200);
  EXPECT_LT(watched["largest_message_bytes"].get<double>(), 1e6);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(log, m, std::regex(R"(stopped: \d+ frames shown, (\d+) samples refused)"))) << log.substr(0, 2000);
  EXPECT_EQ(std::stoi(m[1].str()), kHostileFrames);
  EXPECT_LT(usage.peak_rss_mb - peak_at_start_mb, 40.0);
  EXPECT_LT(log.size(), 20'000u) << "refusals are logged with the id's head, one line a second";
  std::cout << "[ measured ] roadcast-view peak RSS " << peak_at_start_mb << " MB at start, " << usage.peak_rss_mb << " MB after "
            << kHostileFrames << " frames of 500 agents with 200 KB source ids; log " << log.size() << " bytes\n";
}

}  // namespace
}  // namespace roadcast

// The health contract consumers and systemd rely on, with the services as separate processes:
// liveliness (a consumer learns a stage died within the lease), the deadline on the data topics,
// and sd_notify (READY, a watchdog fed from the processing loop, STOPPING) over a real notify
// socket. Each test on its own domain.
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <mutex>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "data/synthetic_scene.h"
#include "dds/builtin_qos.h"
#include "dds/participant.h"
#include "dds/reader_sample_limit.h"
#include "roadcast_dds/roadcastPubSubTypes.h"
#include "steps/agent_frame_conversion.h"
#include "util/child_process.h"

namespace roadcast {
namespace {

using util::ChildProcess;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

std::unique_ptr<ChildProcess> start_service(const std::string& name, int domain, const std::vector<std::string>& extra = {}) {
  std::vector<std::string> args = {"--domain", std::to_string(domain), "--log-level", "warn"};
  args.insert(args.end(), extra.begin(), extra.end());
  return std::make_unique<ChildProcess>(ROADCAST_SERVICE_DIR "/roadcast-" + name, args);
}

// When a reader saw its writers alive, and when it saw one of them die.
struct LivelinessLog {
  std::mutex mutex;
  std::optional<Clock::time_point> alive, lost;
  dds::ReaderEvents events() {
    dds::ReaderEvents e;
    e.liveliness = [this](int alive_count, int not_alive_count) {
      std::lock_guard lock(mutex);
      if (alive_count > 0 && !alive) alive = Clock::now();
      if (not_alive_count > 0 && !lost) lost = Clock::now();
    };
    return e;
  }
  bool saw_alive() {
    std::lock_guard lock(mutex);
    return alive.has_value();
  }
};

template <typename T, typename PST>
double seconds_to_learn_of_a_kill(const std::string& service, const std::string& topic, int domain, double lease_s) {
  auto child = start_service(service, domain);
  LivelinessLog log;  // before the participant and its reader: it outlives their callbacks
  dds::DdsParticipant p(domain, ROADCAST_DEFAULT_DDS_PROFILE);
  dds::Reader<T, PST> reader(p, topic, dds::requesting(p.reader_qos(topic), 0.0, lease_s));
  reader.listen(log.events());
  const auto deadline = Clock::now() + 30s;
  while (!log.saw_alive() && Clock::now() < deadline) std::this_thread::sleep_for(10ms);
  if (!log.saw_alive()) return -1;
  std::this_thread::sleep_for(300ms);
  const auto killed = Clock::now();
  child->signal(SIGKILL);
  child->wait(5s);
  while (Clock::now() - killed < 5s) {
    {
      std::lock_guard lock(log.mutex);
      if (log.lost) return std::chrono::duration<double>(*log.lost - killed).count();
    }
    std::this_thread::sleep_for(2ms);
  }
  return 99;
}

// Every service's writers offer a 0.5 s liveliness lease: a consumer that requests it learns of a
// kill -9 within it (the lease, plus this shared machine's scheduling).
TEST(Health, AConsumerLearnsAStageDiedWithinTheLease) {
  const double lease_s = 0.5;
  using namespace ::roadcast_msgs::msg;
  const std::vector<std::pair<std::string, double>> learned = {
      {"roadcast-graph rc/graph",
       seconds_to_learn_of_a_kill<TrafficGraph, TrafficGraphPubSubType>("graph", core::kGraphTopic, 81, lease_s)},
      {"roadcast-trajectory rc/trajectory_forecast", seconds_to_learn_of_a_kill<TrajectoryForecast, TrajectoryForecastPubSubType>(
                                                         "trajectory", core::kTrajectoryForecastTopic, 81, lease_s)},
      {"roadcast-spectral rc/spectrum_forecast",
       seconds_to_learn_of_a_kill<SpectrumForecast, SpectrumForecastPubSubType>("spectral", core::kSpectrumForecastTopic, 81, lease_s)},
      {"roadcast-behavior rc/behavior",
       seconds_to_learn_of_a_kill<BehaviorForecast, BehaviorForecastPubSubType>("behavior", core::kBehaviorTopic, 81, lease_s)},
      {"roadcast-behavior rc/status",
       seconds_to_learn_of_a_kill<ServiceStatus, ServiceStatusPubSubType>("behavior", core::kStatusTopic, 81, lease_s)},
  };
  for (const auto& [what, s] : learned) {
    EXPECT_GT(s, 0.0) << what << ": its writer never came alive";
    EXPECT_LT(s, 0.6) << what << ": learned of the kill after " << s << " s";
    std::cout << "[ measured ] " << what << ": kill -9 learned after " << s << " s\n";
  }
}

// The trajectory forecasts offer a 1 s deadline: a consumer that requests it hears when the
// forecasts stop, and one that requests a shorter deadline than offered is told it cannot match.
TEST(Health, TheForecastTopicsOfferADeadline) {
  const int domain = 82;
  auto child = start_service("trajectory", domain);
  // What the readers' callbacks fill: declared before the readers, so it outlives them.
  std::atomic<int> samples = 0, missed = 0, incompatible = 0;
  std::mutex mutex;
  std::optional<Clock::time_point> first_missed;
  dds::DdsParticipant p(domain, ROADCAST_DEFAULT_DDS_PROFILE);
  dds::Writer<::roadcast_msgs::msg::AgentFrame, ::roadcast_msgs::msg::AgentFramePubSubType> writer(p, core::kAgentsTopic);
  using ForecastReader = dds::Reader<::roadcast_msgs::msg::TrajectoryForecast, ::roadcast_msgs::msg::TrajectoryForecastPubSubType>;
  ForecastReader reader(p, core::kTrajectoryForecastTopic, dds::requesting(p.reader_qos(core::kTrajectoryForecastTopic), 1.0, 0.0));
  ForecastReader too_demanding(p, core::kTrajectoryForecastTopic, dds::requesting(p.reader_qos(core::kTrajectoryForecastTopic), 0.2, 0.0));
  reader.listen({[&] {
                   ::roadcast_msgs::msg::TrajectoryForecast f;
                   while (reader.take(f)) ++samples;
                 },
                 {},
                 [&](std::uint64_t) {
                   std::lock_guard lock(mutex);
                   if (!first_missed) first_missed = Clock::now();
                   ++missed;
                 },
                 {}});
  too_demanding.listen({{}, {}, {}, [&](int) { ++incompatible; }});
  ASSERT_TRUE(dds::wait_for_matched(writer, 1, 30s));
  ASSERT_TRUE(dds::wait_for_matched(reader, 1, 30s));
  core::Frame f;
  f.agents.resize(3);
  for (std::size_t i = 0; i < 3; ++i) f.agents[i].id = i + 1;
  Clock::time_point last_sent;
  for (std::uint64_t k = 0; k < 30 || samples < 10; ++k) {
    f.stamp_ns = static_cast<std::int64_t>(k) * 100'000'000;
    f.sequence = k;
    for (auto& a : f.agents) a.x_m += 2.0;
    ::roadcast_msgs::msg::AgentFrame s = steps::to_agent_frame("deadline", f);
    writer.write(s);
    last_sent = Clock::now();
    std::this_thread::sleep_for(100ms);
    ASSERT_LT(k, 300u) << "forecasts never came";
  }
  EXPECT_EQ(missed, 0) << "no deadline missed while forecasts come at 10 Hz";
  std::this_thread::sleep_for(2500ms);
  std::lock_guard lock(mutex);
  ASSERT_TRUE(first_missed) << "the forecasts stopped: the deadline was missed";
  const double after_s = std::chrono::duration<double>(*first_missed - last_sent).count();
  EXPECT_GT(after_s, 0.9);
  EXPECT_LT(after_s, 1.6);
  EXPECT_GT(incompatible, 0) << "a 0.2 s deadline is more than the 1 s offered";
  EXPECT_EQ(too_demanding.matched(), 0);
  std::cout << "[ measured ] deadline missed " << after_s << " s after the last forecast's frame\n";
}

// Seconds from creating a participant with a reader on rc/agents until its first sample, against
// a source already running at 10 Hz; 10 s when none came.
double seconds_to_first_sample(int domain) {
  const auto start = Clock::now();
  dds::DdsParticipant p(domain, ROADCAST_DEFAULT_DDS_PROFILE);
  dds::Reader<::roadcast_msgs::msg::AgentFrame, ::roadcast_msgs::msg::AgentFramePubSubType> reader(p, core::kAgentsTopic);
  while (Clock::now() - start < 10s) {
    ::roadcast_msgs::msg::AgentFrame f;
    if (reader.wait(5ms) && reader.take(f)) return std::chrono::duration<double>(Clock::now() - start).count();
  }
  return 10;
}

// Keeps both cores busy while it lives: the loaded machine of the discovery cases.
class BusyCores {
 public:
  BusyCores() {
    for (int i = 0; i < 2; ++i) {
      threads_.emplace_back([this] {
        volatile std::uint64_t x = 0;
        while (!stop_) x = x + 1;  // a volatile store each turn: the loop is not optimized away
      });
    }
  }
  ~BusyCores() {
    stop_ = true;
    for (auto& t : threads_) t.join();
  }

 private:
  std::atomic<bool> stop_ = false;
  std::vector<std::thread> threads_;
};

// A new participant receives its first sample within 0.5 s of starting in at least 19 of 20
// starts, on an idle and on a loaded machine (before the loopback profile's 0.1 s announcement
// period, one start in two took 1.5 to 2.9 s). The source is a roadcast-replay at 10 Hz, so a
// sample is due every 0.1 s once matched.
TEST(Discovery, ANewParticipantHasItsFirstSampleWithinHalfASecond) {
  const int domain = 84;
  auto replay = std::make_unique<ChildProcess>(
      ROADCAST_REPLAY_TOOL, std::vector<std::string>{"--domain", std::to_string(domain), "--synthetic", "--agents", "30", "--duration",
                                                     "30", "--loop", "--log-level", "warn"});
  ASSERT_LT(seconds_to_first_sample(domain), 10) << "the replay never published";
  for (const bool loaded : {false, true}) {
    std::optional<BusyCores> busy;
    if (loaded) busy.emplace();
    std::vector<double> times;
    for (int i = 0; i < 20; ++i) times.push_back(seconds_to_first_sample(domain));
    const auto within = std::count_if(times.begin(), times.end(), [](double t) { return t <= 0.5; });
    std::sort(times.begin(), times.end());
    EXPECT_GE(within, 19) << (loaded ? "loaded" : "idle") << ": slowest " << times.back() << " s";
    std::cout << "[ measured ] " << (loaded ? "loaded" : "idle") << " machine: first sample within 0.5 s in " << within
              << " of 20 starts; median " << times[10] << " s, slowest " << times.back() << " s\n";
  }
}

// A notify socket as systemd makes one: a Unix datagram socket whose path NOTIFY_SOCKET names.
class NotifySocket {
 public:
  NotifySocket() : path_(::testing::TempDir() + "/notify-" + std::to_string(getpid())) {
    fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::snprintf(addr.sun_path, sizeof(addr.sun_path), "%s", path_.c_str());
    unlink(path_.c_str());
    if (bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0) throw std::runtime_error("cannot bind " + path_);
    timeval tv{0, 20'000};
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
  }
  ~NotifySocket() {
    close(fd_);
    unlink(path_.c_str());
  }
  const std::string& path() const { return path_; }
  // The next message, or empty after 20 ms.
  std::string receive() {
    char buf[4096];
    const ssize_t n = recv(fd_, buf, sizeof(buf), 0);
    return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string();
  }

 private:
  std::string path_;
  int fd_ = -1;
};

// roadcast-graph under systemd's notify protocol, its watchdog at 0.2 s: READY=1, then WATCHDOG=1
// every 0.1 s; frames that take about 0.75 s each (1,500 agents within 8 x 12 m, the cost limit lifted)
// starve the watchdog, as a stuck loop would, so systemd would restart it; then the pings resume,
// and SIGTERM sends STOPPING=1.
TEST(Health, SystemdHearsReadyAWatchdogFedByTheLoopAndStopping) {
  const int domain = 83;
  NotifySocket notify;
  setenv("NOTIFY_SOCKET", notify.path().c_str(), 1);
  setenv("WATCHDOG_USEC", "200000", 1);
  const std::string config = ::testing::TempDir() + "/unlimited.pbtxt";
  std::ofstream(config) << "graph { max_edges: 100000000 }\n";
  auto child = start_service("graph", domain, {"--config", config});
  unsetenv("NOTIFY_SOCKET");
  unsetenv("WATCHDOG_USEC");
  std::vector<std::pair<Clock::time_point, std::string>> messages;
  auto listen_for = [&](std::chrono::milliseconds d) {
    const auto end = Clock::now() + d;
    while (Clock::now() < end) {
      if (std::string m = notify.receive(); !m.empty()) messages.emplace_back(Clock::now(), m);
    }
  };
  auto longest_ping_gap = [&](std::size_t from) {
    double longest = 0;
    std::optional<Clock::time_point> previous;
    for (std::size_t i = from; i < messages.size(); ++i) {
      if (messages[i].second != "WATCHDOG=1") continue;
      if (previous) longest = std::max(longest, std::chrono::duration<double>(messages[i].first - *previous).count());
      previous = messages[i].first;
    }
    return longest;
  };
  listen_for(3s);
  ASSERT_FALSE(messages.empty()) << "nothing on the notify socket";
  EXPECT_EQ(messages.front().second.rfind("READY=1", 0), 0u) << messages.front().second;
  std::size_t pings = 0;
  for (const auto& [t, m] : messages) pings += m == "WATCHDOG=1";
  EXPECT_GE(pings, 10u) << "WATCHDOG=1 every 0.1 s once ready";
  EXPECT_LT(longest_ping_gap(0), 0.2) << "an idle loop feeds the watchdog in time";

  dds::DdsParticipant p(domain, ROADCAST_DEFAULT_DDS_PROFILE);
  dds::Writer<::roadcast_msgs::msg::AgentFrame, ::roadcast_msgs::msg::AgentFramePubSubType> writer(p, core::kAgentsTopic);
  // Each graph is of 1.1 million edges, 18 MB: over rc/graph's reader limit, so this reader allows more.
  dds::Reader<::roadcast_msgs::msg::TrafficGraph, ::roadcast_msgs::msg::TrafficGraphPubSubType> graphs(
      p, core::kGraphTopic, dds::limiting_samples_to(p.reader_qos(core::kGraphTopic), 64));
  ASSERT_TRUE(dds::wait_for_matched(writer, 1, 30s));
  ASSERT_TRUE(dds::wait_for_matched(graphs, 1, 30s));
  const std::size_t before = messages.size();
  core::Frame crowd;
  for (int i = 0; i < 1500; ++i) {
    core::Agent a;
    a.id = static_cast<core::AgentId>(i + 1);
    a.x_m = 8.0 * (i % 32) / 32;
    a.y_m = 8.0 * (i / 32) / 32;
    crowd.agents.push_back(a);
  }
  for (std::uint64_t k = 0; k < 4; ++k) {
    crowd.stamp_ns = static_cast<std::int64_t>(k + 1) * 100'000'000;
    crowd.sequence = k;
    ::roadcast_msgs::msg::AgentFrame s = steps::to_agent_frame("crowd", crowd);
    writer.write(s);
  }
  // Until the service has published the four graphs (how long depends on the machine and its
  // load, so no fixed wait): then its loop is idle again.
  int graphs_out = 0;
  for (const auto end = Clock::now() + 60s; graphs_out < 4 && Clock::now() < end;) {
    listen_for(50ms);
    ::roadcast_msgs::msg::TrafficGraph g;
    while (graphs.take(g)) ++graphs_out;
  }
  ASSERT_EQ(graphs_out, 4) << "the service published a graph of each crowded frame";
  const double starved_s = longest_ping_gap(before);
  EXPECT_GT(starved_s, 0.2) << "a loop busy on one sample for longer than the watchdog period stops the pings";
  const std::size_t after = messages.size();
  listen_for(1s);
  EXPECT_LT(longest_ping_gap(after), 0.2) << "and they resume when it is done";
  child->signal(SIGTERM);
  listen_for(1s);
  EXPECT_EQ(child->wait(5s), 0);
  EXPECT_EQ(messages.back().second, "STOPPING=1");
  std::cout << "[ measured ] watchdog pings starved for " << starved_s << " s by frames of 1,500 agents\n";
}

}  // namespace
}  // namespace roadcast

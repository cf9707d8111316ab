// roadcast-graph as a separate process, driven over DDS on loopback, each test on its own domain.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>

#include <csignal>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "data/synthetic_scene.h"
#include "dds/participant.h"
#include "graph/graph_stage.h"
#include "roadcast_dds/roadcastPubSubTypes.h"
#include "steps/agent_frame_conversion.h"
#include "util/child_process.h"

namespace roadcast {
namespace {

using util::ChildProcess;
using namespace std::chrono_literals;
using AgentsWriter = dds::Writer<::roadcast_msgs::msg::AgentFrame, ::roadcast_msgs::msg::AgentFramePubSubType>;
using GraphReader = dds::Reader<::roadcast_msgs::msg::TrafficGraph, ::roadcast_msgs::msg::TrafficGraphPubSubType>;
using StatusReader = dds::Reader<::roadcast_msgs::msg::ServiceStatus, ::roadcast_msgs::msg::ServiceStatusPubSubType>;

const std::string kProfile = ROADCAST_DEFAULT_DDS_PROFILE;

// The tests send frames faster than real time and check every one: a queue deeper than the
// default (8 per source) keeps a stall of this shared 2-core machine from letting frames go.
std::unique_ptr<ChildProcess> start_graph_service(int domain) {
  const std::string config = ::testing::TempDir() + "/deep_queue.pbtxt";
  std::ofstream(config) << "sources { max_pending_per_source: 256 }\n";
  return std::make_unique<ChildProcess>(ROADCAST_GRAPH_SERVICE,
                                        std::vector<std::string>{"--domain", std::to_string(domain), "--config", config});
}

core::Scene small_scene() {
  config::SyntheticConfig c;
  c.set_agents(40);
  c.set_duration_s(3);
  c.set_warmup_s(5);
  c.set_density_per_km_lane(40);  // some edges to compare
  return data::generate_synthetic_scene(c).scene;
}

// Collects rc/graph samples until `count` arrived or the timeout.
std::vector<::roadcast_msgs::msg::TrafficGraph> collect(GraphReader& reader, std::size_t count, std::chrono::milliseconds timeout) {
  std::vector<::roadcast_msgs::msg::TrafficGraph> out;
  const auto end = std::chrono::steady_clock::now() + timeout;
  ::roadcast_msgs::msg::TrafficGraph g;
  while (out.size() < count && std::chrono::steady_clock::now() < end) {
    reader.wait(50ms);
    while (reader.take(g)) out.push_back(g);
  }
  return out;
}

// The latest status of the service whose counters satisfy `done`, or the last one seen.
::roadcast_msgs::msg::ServiceStatus await_status(StatusReader& reader,
                                                 const std::function<bool(const ::roadcast_msgs::msg::ServiceStatus&)>& done,
                                                 std::chrono::milliseconds timeout) {
  ::roadcast_msgs::msg::ServiceStatus s, last;
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    reader.wait(100ms);
    while (reader.take(s)) {
      last = s;
      if (done(s)) return s;
    }
  }
  return last;
}

std::uint64_t rejected(const ::roadcast_msgs::msg::ServiceStatus& s, const std::string& reason) {
  for (const auto& r : s.rejected()) {
    if (r.reason() == reason) return r.count();
  }
  return 0;
}

// What a test talks to the service with, on one participant: a writer of rc/agents and readers of
// rc/graph and rc/status.
struct Client {
  explicit Client(int domain)
      : p(domain, kProfile), writer(p, core::kAgentsTopic), reader(p, core::kGraphTopic), status(p, core::kStatusTopic) {}
  // The writer and the graph reader matched the service.
  bool matched() { return dds::wait_for_matched(writer, 1, 20s) && dds::wait_for_matched(reader, 1, 20s); }

  dds::DdsParticipant p;
  AgentsWriter writer;
  GraphReader reader;
  StatusReader status;
};

TEST(GraphService, ForecastsEveryFrameAsTheLibraryDoes) {
  const int domain = 61;
  auto service = start_graph_service(domain);
  Client c(domain);
  ASSERT_TRUE(c.matched());

  const core::Scene scene = small_scene();
  for (const core::Frame& f : scene.frames) {
    ::roadcast_msgs::msg::AgentFrame sample = steps::to_agent_frame("scene-a", f);
    ASSERT_TRUE(c.writer.write(sample));
    std::this_thread::sleep_for(2ms);
  }
  const auto got = collect(c.reader, scene.frames.size(), 30s);
  ASSERT_EQ(got.size(), scene.frames.size());

  graph::GraphStage expected{config::GraphServiceConfig()};
  for (std::size_t i = 0; i < scene.frames.size(); ++i) {
    core::Frame f = scene.frames[i];
    const graph::GraphStageResult r = expected.process("scene-a", f);
    ASSERT_TRUE(r.output);
    const ::roadcast_msgs::msg::TrafficGraph& g = got[i];
    EXPECT_EQ(g.source_id(), "scene-a");
    EXPECT_EQ(g.stamp_ns(), f.stamp_ns);
    EXPECT_EQ(g.sequence_number(), f.sequence);
    ASSERT_EQ(g.agent_ids(), r.output->frame.graph.ids);
    ASSERT_EQ(g.edges().size(), r.output->frame.graph.edges.size());
    EXPECT_EQ(g.component_count(), r.output->frame.graph.components.size());
    const Eigen::MatrixXd e = r.output->frame.spectrum.agent_embedding(r.output->frame.graph.size());
    for (int a = 0; a < e.rows(); ++a) {
      for (int k = 0; k < e.cols(); ++k) ASSERT_NEAR(g.embedding()[a * e.cols() + k], e(a, k), 1e-12);
    }
    for (std::size_t a = 0; a < g.agent_ids().size(); ++a) {
      const auto theta = r.output->degrees->theta(g.agent_ids()[a]);
      ASSERT_TRUE(theta);
      EXPECT_EQ(g.theta()[a], *theta);
    }
  }
  service->signal(SIGTERM);
  EXPECT_EQ(service->wait(5s), 0);
}

TEST(GraphService, RefusesBadSamplesCountsThemAndForecastsTheValidOnes) {
  const int domain = 62;
  auto service = start_graph_service(domain);
  Client c(domain);
  ASSERT_TRUE(c.matched());

  const core::Scene scene = small_scene();
  std::vector<::roadcast_msgs::msg::AgentFrame> samples;
  auto valid = [&](std::size_t i) { return steps::to_agent_frame("cam", scene.frames[i]); };
  samples.push_back(valid(0));
  ::roadcast_msgs::msg::AgentFrame nan = valid(1);
  nan.agents()[0].x_m(std::nan(""));
  samples.push_back(nan);  // one agent refused, the frame kept
  ::roadcast_msgs::msg::AgentFrame dup = valid(2);
  dup.agents()[1].id(dup.agents()[0].id());
  samples.push_back(dup);  // both copies refused
  ::roadcast_msgs::msg::AgentFrame back = valid(0);
  back.sequence_number(99);
  samples.push_back(back);  // stamp going backwards: frame refused
  ::roadcast_msgs::msg::AgentFrame empty = valid(3);
  empty.agents().clear();
  samples.push_back(empty);  // refused
  ::roadcast_msgs::msg::AgentFrame huge = valid(4);
  huge.agents().resize(10000, huge.agents()[0]);
  for (std::size_t i = 0; i < huge.agents().size(); ++i) huge.agents()[i].id(100000 + i);
  samples.push_back(huge);  // too many agents: refused
  ::roadcast_msgs::msg::AgentFrame long_name = valid(5);
  long_name.source_id(std::string(5000, 'x'));
  samples.push_back(long_name);  // oversized source id: refused
  ::roadcast_msgs::msg::AgentFrame bad_class = valid(6);
  bad_class.agents()[0].agent_class(static_cast<std::uint8_t>(77));
  samples.push_back(bad_class);  // one agent refused
  samples.push_back(valid(7));
  for (auto& s : samples) {
    ASSERT_TRUE(c.writer.write(s));
    std::this_thread::sleep_for(5ms);
  }
  // Frames 0, 1, 2, the bad-class frame 6 and frame 7 are forecast.
  const auto got = collect(c.reader, 5, 20s);
  ASSERT_EQ(got.size(), 5u);
  std::vector<std::uint64_t> sequences;
  for (const auto& g : got) sequences.push_back(g.sequence_number());
  EXPECT_EQ(sequences, (std::vector<std::uint64_t>{0, 1, 2, 6, 7}));
  EXPECT_EQ(got[1].agent_ids().size(), scene.frames[1].agents.size() - 1);
  EXPECT_EQ(got[2].agent_ids().size(), scene.frames[2].agents.size() - 2);

  const auto s = await_status(
      c.status, [](const auto& s) { return s.frames_in() >= 9; }, 10s);
  EXPECT_EQ(s.frames_in(), 9u);
  EXPECT_EQ(s.frames_out(), 5u);
  EXPECT_EQ(rejected(s, "non_finite_value"), 1u);
  EXPECT_EQ(rejected(s, "duplicate_id"), 2u);
  EXPECT_EQ(rejected(s, "stamp_not_increasing"), 1u);
  EXPECT_EQ(rejected(s, "empty_frame"), 1u);
  EXPECT_EQ(rejected(s, "too_many_agents"), 1u);
  EXPECT_EQ(rejected(s, "oversized_source_id"), 1u);
  EXPECT_EQ(rejected(s, "unknown_class"), 1u);
  EXPECT_EQ(s.dropped(), 1u) << "only frame 5 of 'cam' never arrived (it went out under another name); the refused "
                                "ones count once, as refusals";
  service->signal(SIGTERM);
  EXPECT_EQ(service->wait(5s), 0);
}

// One source floods rc/agents as fast as this process can write while another sends at 10 Hz:
// the calm source loses nothing and waits no longer than a few processings, the service keeps
// publishing rc/status once a second, and the flooding source's surplus counts as dropped. This
// process reads rc/graph as a prompt consumer does (on arrival), so what it measures is the
// service.
// Whatever bytes it is given, under AgentFrame's type name: what a broken writer, or one of
// another vendor with another idea of the type, can put on the wire.
class RawAgentFrameType : public eprosima::fastdds::dds::TopicDataType {
 public:
  RawAgentFrameType() {
    setName(::roadcast_msgs::msg::AgentFramePubSubType().getName());
    m_typeSize = 1 << 16;
    m_isGetKeyDefined = false;
  }
  bool serialize(void* data, eprosima::fastrtps::rtps::SerializedPayload_t* payload) override {
    const auto* bytes = static_cast<std::string*>(data);
    std::memcpy(payload->data, bytes->data(), bytes->size());
    payload->length = static_cast<std::uint32_t>(bytes->size());
    return true;
  }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t*, void*) override { return false; }
  std::function<std::uint32_t()> getSerializedSizeProvider(void* data) override {
    const auto n = static_cast<std::uint32_t>(static_cast<std::string*>(data)->size());
    return [n] { return n; };
  }
  void* createData() override { return new std::string(); }
  void deleteData(void* data) override { delete static_cast<std::string*>(data); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

// Found by fuzz_agent_frame: a sample whose CDR encapsulation header is wrong made fastddsgen's
// deserialize throw inside the service's take, on Fast DDS's receive thread, and the service
// ended. Now each such sample is dropped and counted, and the valid frames around them go on.
TEST(GraphService, SamplesThatDoNotDeserializeAreCountedAndEndNothing) {
  const int domain = 63;
  auto service = start_graph_service(domain);
  Client c(domain);
  dds::DdsParticipant hostile_participant(domain, kProfile);
  auto* raw_topic = hostile_participant.topic(core::kAgentsTopic, new RawAgentFrameType());
  auto* raw_writer = hostile_participant.publisher()->create_datawriter(raw_topic, hostile_participant.writer_qos(core::kAgentsTopic));
  ASSERT_NE(raw_writer, nullptr);
  const auto until = std::chrono::steady_clock::now() + 20s;
  eprosima::fastdds::dds::PublicationMatchedStatus raw_matched;
  while (raw_writer->get_publication_matched_status(raw_matched), raw_matched.current_count < 1) {
    ASSERT_LT(std::chrono::steady_clock::now(), until) << "the raw writer never matched the service";
    std::this_thread::sleep_for(5ms);
  }
  ASSERT_TRUE(c.matched());

  const core::Scene scene = small_scene();
  constexpr std::size_t kFrames = 20;
  for (std::size_t i = 0; i < kFrames; ++i) {
    ::roadcast_msgs::msg::AgentFrame valid = steps::to_agent_frame("cam", scene.frames[i]);
    ASSERT_TRUE(c.writer.write(valid));
    eprosima::fastrtps::rtps::SerializedPayload_t payload(1 << 16);
    ASSERT_TRUE(::roadcast_msgs::msg::AgentFramePubSubType().serialize(&valid, &payload));
    std::string bad_header("\xff\x6e\xff\xff", 4);                                           // the fuzzer's find
    std::string one_byte("?", 1);                                                            // no header at all
    std::string truncated(reinterpret_cast<const char*>(payload.data), payload.length / 2);  // cut mid-agent
    for (std::string* bytes : {&bad_header, &one_byte, &truncated}) ASSERT_EQ(raw_writer->write(bytes), true);
    std::this_thread::sleep_for(20ms);
  }
  const auto got = collect(c.reader, kFrames, 20s);
  EXPECT_EQ(got.size(), kFrames) << "every valid frame is forecast";
  // Each is counted as the service takes it; on this shared machine the reader's history (keep
  // last 32, both writers') may let a few go untaken in a stall, uncounted as any lost sample is.
  const auto s = await_status(
      c.status, [](const auto& s) { return rejected(s, "malformed_sample") >= 3 * kFrames; }, 5s);
  EXPECT_LE(rejected(s, "malformed_sample"), 3 * kFrames);
  EXPECT_GE(rejected(s, "malformed_sample"), 3 * kFrames * 3 / 4);
  std::cout << "[ measured ] " << rejected(s, "malformed_sample") << " of " << 3 * kFrames << " samples that do not deserialize counted, "
            << got.size() << " of " << kFrames << " valid frames forecast\n";
  EXPECT_EQ(s.frames_out(), kFrames);
  hostile_participant.publisher()->delete_datawriter(raw_writer);
  service->signal(SIGTERM);
  EXPECT_EQ(service->wait(5s), 0) << "the service ran to a clean stop";
}

TEST(GraphService, UnderAFloodTheStatusKeepsItsPeriodAndOtherSourcesLoseNothing) {
  const int domain = 67;
  auto service = std::make_unique<ChildProcess>(ROADCAST_GRAPH_SERVICE, std::vector<std::string>{"--domain", std::to_string(domain)});
  dds::DdsParticipant p(domain, kProfile);
  // What the readers' callbacks fill: declared before the readers, so it outlives them.
  std::mutex mutex;
  std::map<std::uint64_t, std::chrono::steady_clock::time_point> calm_received;
  std::vector<std::chrono::steady_clock::time_point> status_at;
  ::roadcast_msgs::msg::ServiceStatus last;
  // Two writers, as two sources would be in a vehicle: each with its own history.
  AgentsWriter writer(p, core::kAgentsTopic);
  AgentsWriter flood_writer(p, core::kAgentsTopic);
  GraphReader reader(p, core::kGraphTopic);
  StatusReader status(p, core::kStatusTopic);
  ASSERT_TRUE(dds::wait_for_matched(writer, 1, 20s));
  ASSERT_TRUE(dds::wait_for_matched(flood_writer, 1, 20s));
  ASSERT_TRUE(dds::wait_for_matched(reader, 1, 20s));
  reader.on_data([&] {
    ::roadcast_msgs::msg::TrafficGraph g;
    while (reader.take(g)) {
      std::lock_guard lock(mutex);
      if (g.source_id() == "calm") calm_received.emplace(g.sequence_number(), std::chrono::steady_clock::now());
    }
  });
  status.on_data([&] {
    ::roadcast_msgs::msg::ServiceStatus st;
    while (status.take(st)) {
      std::lock_guard lock(mutex);
      if (st.state() == ::roadcast_msgs::msg::ServiceStatus_Constants::RUNNING) status_at.push_back(std::chrono::steady_clock::now());
      last = st;
    }
  });
  config::SyntheticConfig c;
  c.set_agents(270);
  c.set_duration_s(2);
  c.set_warmup_s(5);
  const core::Scene scene = data::generate_synthetic_scene(c).scene;
  // The calm source: 10 Hz stamps; its first frames until one comes through (discovery is not
  // what this measures).
  ::roadcast_msgs::msg::AgentFrame calm = steps::to_agent_frame("calm", scene.frames[0]);
  std::uint64_t calm_sequence = 0;
  auto send_calm = [&] {
    calm.stamp_ns(static_cast<std::int64_t>(calm_sequence) * 100'000'000);
    calm.sequence_number(calm_sequence++);
    writer.write(calm);
  };
  for (int k = 0; k < 100; ++k) {
    send_calm();
    std::this_thread::sleep_for(50ms);
    std::lock_guard lock(mutex);
    if (!calm_received.empty()) break;
  }
  const std::uint64_t first_measured = calm_sequence;
  std::map<std::uint64_t, std::chrono::steady_clock::time_point> calm_sent;
  // The flood: 270 agents at 5 kHz, twice what the graph stage computes in a second (about 0.4 ms
  // a frame), stamped 10 ms apart.
  std::uint64_t flood_sequence = 0;
  const auto start = std::chrono::steady_clock::now();
  auto next_calm = start, next_flood = start;
  while (std::chrono::steady_clock::now() - start < 6s) {
    ::roadcast_msgs::msg::AgentFrame f = steps::to_agent_frame("flood", scene.frames[flood_sequence % scene.frames.size()]);
    f.stamp_ns(static_cast<std::int64_t>(flood_sequence) * 10'000'000);
    f.sequence_number(flood_sequence++);
    flood_writer.write(f);
    if (const auto now = std::chrono::steady_clock::now(); now >= next_calm) {
      calm_sent[calm_sequence] = now;
      send_calm();
      next_calm += 100ms;
    }
    next_flood += 200us;
    std::this_thread::sleep_until(next_flood);
  }
  const auto status_end = std::chrono::steady_clock::now();
  for (int i = 0; i < 100; ++i) {
    std::this_thread::sleep_for(100ms);
    std::lock_guard lock(mutex);
    if (last.frames_in() >= flood_sequence + calm_sequence && std::chrono::steady_clock::now() - status_end > 1200ms) break;
  }
  std::lock_guard lock(mutex);
  ASSERT_GT(flood_sequence, 20000u) << "a flood: more than the service can take";
  std::vector<double> latencies_ms;
  for (const auto& [seq, sent] : calm_sent) {
    const auto got = calm_received.find(seq);
    if (got != calm_received.end()) latencies_ms.push_back(std::chrono::duration<double, std::milli>(got->second - sent).count());
  }
  EXPECT_EQ(latencies_ms.size(), calm_sent.size()) << "every frame of the calm source came through (from " << first_measured << ")";
  ASSERT_FALSE(latencies_ms.empty());
  std::sort(latencies_ms.begin(), latencies_ms.end());
  EXPECT_LT(latencies_ms[latencies_ms.size() / 2], 50.0) << "the calm source waits a few processings, not a queue";
  std::vector<std::chrono::steady_clock::time_point> during;
  for (const auto& t : status_at) {
    if (t >= start && t <= status_end) during.push_back(t);
  }
  ASSERT_GE(during.size(), 4u) << "rc/status kept coming during the flood";
  double longest_gap_s = std::chrono::duration<double>(during.front() - start).count();
  for (std::size_t i = 1; i < during.size(); ++i) {
    longest_gap_s = std::max(longest_gap_s, std::chrono::duration<double>(during[i] - during[i - 1]).count());
  }
  EXPECT_LT(longest_gap_s, 1.5) << "rc/status keeps its 1 s period under the flood";
  std::cout << "[ measured ] flood " << flood_sequence << " frames in 6 s, " << last.dropped() << " dropped; calm " << latencies_ms.size()
            << " of " << calm_sent.size() << " through, latency median " << latencies_ms[latencies_ms.size() / 2] << " ms, max "
            << latencies_ms.back() << " ms; longest rc/status gap " << longest_gap_s << " s\n";
  EXPECT_GT(last.dropped(), 0u) << "the flood's surplus counts as dropped; in " << last.frames_in() << " out " << last.frames_out()
                                << " sent " << flood_sequence + calm_sequence;
  EXPECT_EQ(last.events().size(), 0u) << "no source was reset or evicted";
  service->signal(SIGTERM);
  EXPECT_EQ(service->wait(5s), 0);
}

TEST(GraphService, StopsCleanlyOnSigtermAndSigint) {
  for (const int sig : {SIGTERM, SIGINT}) {
    auto service = start_graph_service(63);
    dds::DdsParticipant p(63, kProfile);
    StatusReader status(p, core::kStatusTopic);
    ASSERT_TRUE(dds::wait_for_matched(status, 1, 20s));
    service->signal(sig);
    const auto start = std::chrono::steady_clock::now();
    EXPECT_EQ(service->wait(2s), 0) << "signal " << sig;
    EXPECT_LT(std::chrono::steady_clock::now() - start, 2s);
  }
}

TEST(GraphService, StartedAfterItsPublisherCatchesUp) {
  const int domain = 64;
  Client c(domain);
  const core::Scene scene = small_scene();
  // Frames published before the service exists are gone (volatile topic); the ones after are not.
  for (int i = 0; i < 3; ++i) {
    ::roadcast_msgs::msg::AgentFrame s = steps::to_agent_frame("late", scene.frames[i]);
    c.writer.write(s);
  }
  auto service = start_graph_service(domain);
  ASSERT_TRUE(c.matched());
  for (std::size_t i = 3; i < 13; ++i) {
    ::roadcast_msgs::msg::AgentFrame s = steps::to_agent_frame("late", scene.frames[i]);
    c.writer.write(s);
    std::this_thread::sleep_for(2ms);
  }
  const auto got = collect(c.reader, 10, 20s);
  ASSERT_EQ(got.size(), 10u);
  EXPECT_EQ(got.front().sequence_number(), 3u);
  EXPECT_EQ(got.back().sequence_number(), 12u);
}

TEST(Tools, ReplayThroughTheServiceToEcho) {
  const int domain = 65;
  auto service = start_graph_service(domain);
  const std::string out = ::testing::TempDir() + "/echo_graph.jsonl";
  ChildProcess echo(ROADCAST_ECHO_TOOL, {"rc/graph", "--domain", std::to_string(domain), "--json", "--count", "10", "--timeout", "60"},
                    out);
  // In a loop until the echo has its samples: it may match the service later than the replay does.
  // Two sources at once: two synthetic scenes of different seeds, played side by side.
  ChildProcess replay(ROADCAST_REPLAY_TOOL,
                      {"--domain", std::to_string(domain), "--synthetic", "--synthetic-sources", "2", "--agents", "30", "--duration", "2",
                       "--rate", "4", "--loop", "--wait-subscribers", "1", "--log-level", "warn"});
  ASSERT_EQ(echo.wait(60s), 0);
  replay.signal(SIGTERM);
  EXPECT_EQ(replay.wait(10s), 0);
  std::ifstream in(out);
  std::string line;
  int lines = 0, first = 0, second = 0;
  while (std::getline(in, line)) {
    if (line.find("\"event\":") != std::string::npos) continue;  // the writers' liveliness, not a sample
    ++lines;
    first += line.find("\"source_id\":\"synthetic-ring-seed1\"") != std::string::npos;
    second += line.find("\"source_id\":\"synthetic-ring-seed2\"") != std::string::npos;
    EXPECT_NE(line.find("\"age_ms\":"), std::string::npos);
  }
  EXPECT_EQ(lines, 10);
  EXPECT_EQ(first + second, 10);
  EXPECT_GT(first, 0);
  EXPECT_GT(second, 0) << "both sources reach the service";
}

// A hostile source's strings as roadcast-echo prints them: control bytes escaped in its summary
// lines (no forged line, no terminal escape), and in --json a byte that is not UTF-8 written as
// U+FFFD (nlohmann's dump threw on it, ending the program).
TEST(Tools, EchoEscapesControlBytesAndWritesNonUtf8AsTheReplacementCharacter) {
  const int domain = 96;
  const std::string hostile = "evil\x1b[2J\nforged line\xff";
  dds::DdsParticipant p(domain, ROADCAST_DEFAULT_DDS_PROFILE);
  AgentsWriter writer(p, core::kAgentsTopic);
  auto echoed = [&](bool json) {
    const std::string out = ::testing::TempDir() + (json ? "/echo_hostile.jsonl" : "/echo_hostile.txt");
    std::vector<std::string> args{"rc/agents", "--domain", std::to_string(domain), "--count", "1", "--timeout", "30", "--liveliness", "0"};
    if (json) args.push_back("--json");
    ChildProcess echo(ROADCAST_ECHO_TOOL, args, out);
    ::roadcast_msgs::msg::AgentFrame f;
    f.source_id(hostile);
    for (std::uint64_t k = 0; !echo.wait(50ms); ++k) {
      f.sequence_number(k);
      writer.write(f);
    }
    EXPECT_EQ(echo.wait(0ms), 0);
    std::ifstream in(out);
    std::vector<std::string> lines;
    for (std::string line; std::getline(in, line);) {
      if (line.find(json ? "\"event\":" : "rc/agents liveliness:") == std::string::npos) lines.push_back(line);  // the writer's liveliness
    }
    return lines;
  };
  const std::vector<std::string> text = echoed(false);
  ASSERT_EQ(text.size(), 1u) << "one sample, one line";
  EXPECT_EQ(text[0].find('\x1b'), std::string::npos) << text[0];
  EXPECT_NE(text[0].find("source evil\\x1b[2J\\nforged line\\xff seq"), std::string::npos) << text[0];
  const std::vector<std::string> json = echoed(true);
  ASSERT_EQ(json.size(), 1u);
  const nlohmann::json sample = nlohmann::json::parse(json[0]);
  EXPECT_EQ(sample.at("source_id"), "evil\x1b[2J\nforged line\xef\xbf\xbd");
}

TEST(Tools, AnUnloadableProfileIsFatal) {
  const std::string bad = ::testing::TempDir() + "/bad_profile.xml";
  std::ofstream(bad) << "<dds><profiles><participant profile_name=\"x\"></profiles>";
  ChildProcess a(ROADCAST_GRAPH_SERVICE, {"--dds-profile", bad, "--log-level", "off"});
  EXPECT_EQ(a.wait(10s), 1);
  ChildProcess b(ROADCAST_GRAPH_SERVICE, {"--dds-profile", bad + ".absent", "--log-level", "off"});
  EXPECT_EQ(b.wait(10s), 1);
}

}  // namespace
}  // namespace roadcast

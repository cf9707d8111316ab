// Endpoint QoS from XML profiles: the shipped file is the built-in QoS, a deployment's file tunes a
// running service's offered QoS without a rebuild, a file that cannot be loaded stops a program
// before it joins the domain, and each reader's sample limit drops larger samples unassembled.
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>

#include <gtest/gtest.h>

#include "dds/builtin_qos.h"
#include "dds/fastdds_log.h"
#include "dds/participant.h"
#include "dds/qos_profiles.h"
#include "dds/reader_sample_limit.h"
#include "loadtest/process_usage.h"
#include "roadcast_dds/roadcastPubSubTypes.h"
#include "runtime/config_check.h"
#include "util/child_process.h"

namespace roadcast {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using eprosima::fastrtps::types::ReturnCode_t;

const std::vector<std::string> kDataTopics = {core::kBehaviorTopic, core::kLoadProbeTopic};

// The built-in data reader's QoS with another sample limit (MB), as the services' inputs have.
eprosima::fastdds::dds::DataReaderQos data_reader_limited_to(const std::string& mb) {
  auto qos = dds::builtin_reader_qos(dds::TopicKind::kData);
  *eprosima::fastrtps::rtps::PropertyPolicyHelper::find_property(qos.properties(), dds::kMaxSampleMbProperty) = mb;
  return qos;
}

fs::path scratch_root() { return fs::temp_directory_path() / ("roadcast-qos-test-" + std::to_string(::getpid())); }

fs::path scratch_dir(const std::string& name) {
  const fs::path dir = scratch_root() / name;
  fs::create_directories(dir);
  return dir;
}

// The files the tests wrote go with the process.
class ScratchCleanup : public ::testing::Environment {
 public:
  void TearDown() override { fs::remove_all(scratch_root()); }
};
const auto* const kCleanup = ::testing::AddGlobalTestEnvironment(new ScratchCleanup);

std::string write_file(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
  return path.string();
}

std::string read_file(const fs::path& path) {
  std::stringstream s;
  s << std::ifstream(path).rdbuf();
  return s.str();
}

TEST(QosProfiles, TheShippedFileIsTheBuiltInQos) {
  dds::DdsParticipant p(58, ROADCAST_DEFAULT_DDS_PROFILE);  // the default QoS file: the shipped one, beside the programs
  // The kind profiles are in the file (not the built-in QoS taken for want of them) ...
  for (const auto kind : {dds::TopicKind::kData, dds::TopicKind::kStatus}) {
    eprosima::fastdds::dds::DataWriterQos w;
    eprosima::fastdds::dds::DataReaderQos r;
    ASSERT_EQ(p.publisher()->get_datawriter_qos_from_profile(dds::writer_profile(kind), w), ReturnCode_t::RETCODE_OK)
        << dds::writer_profile(kind);
    ASSERT_EQ(p.subscriber()->get_datareader_qos_from_profile(dds::reader_profile(kind), r), ReturnCode_t::RETCODE_OK)
        << dds::reader_profile(kind);
    EXPECT_TRUE(w == dds::builtin_writer_qos(kind)) << dds::writer_profile(kind) << " differs from the built-in writer QoS";
    EXPECT_TRUE(r == dds::builtin_reader_qos(kind)) << dds::reader_profile(kind) << " differs from the built-in reader QoS";
  }
  // ... and every topic's endpoints take them, but for the large samples' writers (the graph, the
  // two forecasts, Autoware's objects), which keep their last 2 and are otherwise the data kind's,
  // and the services' inputs' readers, which allow smaller samples.
  for (const auto& topic : kDataTopics) {
    EXPECT_TRUE(p.writer_qos(topic) == dds::builtin_writer_qos(dds::TopicKind::kData)) << topic;
    EXPECT_TRUE(p.reader_qos(topic) == dds::builtin_reader_qos(dds::TopicKind::kData)) << topic;
  }
  EXPECT_TRUE(p.writer_qos(core::kStatusTopic) == dds::builtin_writer_qos(dds::TopicKind::kStatus));
  EXPECT_TRUE(p.reader_qos(core::kStatusTopic) == dds::builtin_reader_qos(dds::TopicKind::kStatus));
  for (const std::string topic :
       {core::kGraphTopic, core::kSpectrumForecastTopic, core::kTrajectoryForecastTopic, core::kAutowareObjectsTopic}) {
    auto expected = dds::builtin_writer_qos(dds::TopicKind::kData);
    expected.history().depth = 2;
    EXPECT_TRUE(p.writer_qos(topic) == expected) << topic << "'s writer";
    EXPECT_EQ(p.writer_qos(topic).history().depth, 2) << topic << "'s writer";
    if (topic != core::kGraphTopic) {
      EXPECT_TRUE(p.reader_qos(topic) == dds::builtin_reader_qos(dds::TopicKind::kData)) << topic << "'s reader";
    }
  }
  EXPECT_TRUE(p.writer_qos(core::kAgentsTopic) == dds::builtin_writer_qos(dds::TopicKind::kData));
  EXPECT_TRUE(p.reader_qos(core::kAgentsTopic) == data_reader_limited_to("8"));
  EXPECT_TRUE(p.reader_qos(core::kGraphTopic) == data_reader_limited_to("16"));
  // The values the README and the health contract promise.
  const auto data = dds::builtin_writer_qos(dds::TopicKind::kData);
  EXPECT_EQ(data.reliability().kind, eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(data.history().depth, 32);
  EXPECT_DOUBLE_EQ(data.liveliness().lease_duration.to_ns() * 1e-9, 0.5);
  EXPECT_DOUBLE_EQ(data.deadline().period.to_ns() * 1e-9, 1.0);
  EXPECT_EQ(dds::builtin_writer_qos(dds::TopicKind::kStatus).durability().kind, eprosima::fastdds::dds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(dds::builtin_reader_qos(dds::TopicKind::kStatus).history().depth, 16);
  EXPECT_EQ(dds::max_sample_bytes(dds::builtin_reader_qos(dds::TopicKind::kData), "data"), 64'000'000u);
  EXPECT_EQ(dds::max_sample_bytes(dds::builtin_reader_qos(dds::TopicKind::kStatus), "status"), 1'000'000u);
  EXPECT_EQ(dds::max_sample_bytes(p.reader_qos(core::kAgentsTopic), "agents"), 8'000'000u);
  EXPECT_EQ(dds::max_sample_bytes(p.reader_qos(core::kGraphTopic), "graph"), 16'000'000u);
  // Autoware's tracker's topic is read as Autoware's tracker publishes it: reliable, volatile, depth 1.
  auto tracker = data_reader_limited_to("8");
  tracker.history().depth = 1;
  EXPECT_TRUE(p.reader_qos(core::kAutowareTrackedObjectsTopic) == tracker);
  EXPECT_EQ(p.reader_qos(core::kAutowareTrackedObjectsTopic).durability().kind, eprosima::fastdds::dds::VOLATILE_DURABILITY_QOS);
  EXPECT_EQ(p.reader_qos(core::kAutowareTrackedObjectsTopic).reliability().kind, eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS);
}

// A writer and a reader of rc/agents in this process, on the shipped profiles, matched.
class ReaderSampleLimit : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(dds::wait_for_matched(writer, 1, 30s)); }
  dds::DdsParticipant p{4, ROADCAST_DEFAULT_DDS_PROFILE};
  dds::Writer<::roadcast_msgs::msg::AgentFrame, ::roadcast_msgs::msg::AgentFramePubSubType> writer{p, core::kAgentsTopic};
  dds::Reader<::roadcast_msgs::msg::AgentFrame, ::roadcast_msgs::msg::AgentFramePubSubType> reader{p, core::kAgentsTopic};
};

// A sample over its reader's limit never reaches the reader, and is counted; one just under it
// arrives whole. rc/agents' reader allows 8 MB: 80 bytes an agent, plus the frame's header.
TEST_F(ReaderSampleLimit, ASampleOverTheLimitIsDroppedAndCountedOneUnderItArrives) {
  using namespace ::roadcast_msgs::msg;
  auto frame = [](std::uint64_t sequence, std::size_t agents) {
    AgentFrame f;
    f.source_id("limit");
    f.sequence_number(sequence);
    f.agents().resize(agents);
    return f;
  };
  const std::uint64_t before = dds::oversized_samples();
  AgentFrame over = frame(1, 8'000'000 / 80), under = frame(2, 7'900'000 / 80), small = frame(3, 10);
  for (AgentFrame* f : {&over, &under, &small}) ASSERT_TRUE(writer.write(*f));
  std::vector<std::pair<std::uint64_t, std::size_t>> taken;  // sequence number, agents
  for (const auto until = std::chrono::steady_clock::now() + 10s; std::chrono::steady_clock::now() < until && taken.size() < 2;) {
    AgentFrame f;
    if (reader.wait(100ms)) {
      while (reader.take(f)) taken.emplace_back(f.sequence_number(), f.agents().size());
    }
  }
  const std::vector<std::pair<std::uint64_t, std::size_t>> expected = {{2, 7'900'000 / 80}, {3, 10}};
  EXPECT_EQ(taken, expected);
  for (const auto until = std::chrono::steady_clock::now() + 5s;
       dds::oversized_samples() == before && std::chrono::steady_clock::now() < until;) {
    std::this_thread::sleep_for(10ms);
  }
  EXPECT_EQ(dds::oversized_samples() - before, 1u);
}

// A reader's payloads are of its limit's size (8 MB on rc/agents), but cost only what their samples
// fill: a history of 32 small frames, left untaken, is a few MB, not 32 x 8 (glibc maps such
// blocks zeroed or takes them fresh from the top of its heap, and either is resident only as written).
TEST_F(ReaderSampleLimit, AFullHistoryCostsWhatItsSamplesFillNotItsLimit) {
  using namespace ::roadcast_msgs::msg;
  const double before_mb = loadtest::read_process_usage(::getpid())->rss_mb;
  for (std::uint64_t k = 0; k < 32; ++k) {
    AgentFrame f;
    f.source_id("small");
    f.sequence_number(k);
    f.agents().resize(10);
    ASSERT_TRUE(writer.write(f));
  }
  ASSERT_TRUE(writer.wait_for_acknowledgments(10s)) << "the reader holds all 32";
  const double after_mb = loadtest::read_process_usage(::getpid())->rss_mb;
  EXPECT_LT(after_mb - before_mb, 16.0) << "32 payloads of 8 MB were written through";
  std::cout << "[ measured ] RSS " << before_mb << " MB before and " << after_mb << " MB after a reader's history of 32 small frames\n";
  int taken = 0;
  for (AgentFrame f; reader.take(f);) ++taken;
  EXPECT_EQ(taken, 32);
}

TEST(ReaderSampleLimitParts, TheRefusalIsRecognisedInFastDdsLog) {
  EXPECT_TRUE(dds::is_oversized_sample_refusal(
      "RTPS_READER_HISTORY",
      "Change payload size of '200000044' bytes is larger than the history payload size of '8000003' bytes and cannot be resized."));
  EXPECT_FALSE(dds::is_oversized_sample_refusal("RTPS_READER_HISTORY", "The Writer GUID_t must be defined"));
  EXPECT_FALSE(dds::is_oversized_sample_refusal("XMLPARSER", "is larger than the history payload size"));
}

TEST(ReaderSampleLimitParts, ALimitIsANumberOfMbUnderAPreallocatedHistory) {
  using eprosima::fastrtps::rtps::PREALLOCATED_MEMORY_MODE;
  using eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  auto properties = [](const std::string& mb) {
    eprosima::fastrtps::rtps::PropertyPolicy policy;
    policy.properties().emplace_back(dds::kMaxSampleMbProperty, mb);
    return policy;
  };
  EXPECT_EQ(dds::max_sample_bytes(PREALLOCATED_MEMORY_MODE, properties("0.5"), "p"), 500'000u);
  EXPECT_EQ(dds::max_sample_bytes(PREALLOCATED_MEMORY_MODE, properties("4000"), "p"), 4'000'000'000u);
  EXPECT_EQ(dds::max_sample_bytes(PREALLOCATED_WITH_REALLOC_MEMORY_MODE, {}, "p"), std::nullopt);
  for (const std::string bad : {"0", "-1", "4000.1", "nan", "inf", "", "8 MB", "8MB"}) {
    EXPECT_THROW(dds::max_sample_bytes(PREALLOCATED_MEMORY_MODE, properties(bad), "p"), runtime::ConfigError) << bad;
  }
  EXPECT_THROW(dds::max_sample_bytes(PREALLOCATED_MEMORY_MODE, {}, "p"), runtime::ConfigError);
  EXPECT_THROW(dds::max_sample_bytes(PREALLOCATED_WITH_REALLOC_MEMORY_MODE, properties("8"), "p"), runtime::ConfigError);
}

// rc/status is keyed by service and instance: a monitor's reader keeps up to 256 instances (Fast
// DDS's default, 10, left the eleventh service of a stack unheard: a sharded deployment has more).
TEST(QosProfiles, AStatusReaderHearsEveryServiceOfALargeStack) {
  const int domain = 7;
  dds::DdsParticipant p(domain, ROADCAST_DEFAULT_DDS_PROFILE);
  using namespace ::roadcast_msgs::msg;
  dds::Reader<ServiceStatus, ServiceStatusPubSubType> reader(p, core::kStatusTopic);
  constexpr int kServices = 40;
  std::vector<std::unique_ptr<dds::Writer<ServiceStatus, ServiceStatusPubSubType>>> writers;
  for (int i = 0; i < kServices; ++i) {
    writers.push_back(std::make_unique<dds::Writer<ServiceStatus, ServiceStatusPubSubType>>(p, core::kStatusTopic));
    ASSERT_TRUE(dds::wait_for_matched(*writers.back(), 1, 30s));
    ServiceStatus st;
    st.service("roadcast-trajectory");
    st.instance("worker-" + std::to_string(i));
    ASSERT_TRUE(writers.back()->write(st));
  }
  std::set<std::string> heard;
  for (const auto until = std::chrono::steady_clock::now() + 10s; heard.size() < kServices && std::chrono::steady_clock::now() < until;) {
    ServiceStatus st;
    if (reader.wait(100ms)) {
      while (reader.take(st)) heard.insert(st.instance());
    }
  }
  EXPECT_EQ(heard.size(), static_cast<std::size_t>(kServices));
}

// Fast DDS keeps the first profile of a name: a process takes one QoS file, and a second is refused.
TEST(QosProfiles, ASecondFileInOneProcessIsRefused) {
  const std::string shipped = dds::default_qos_profile_path();
  dds::load_qos_profiles(shipped);
  EXPECT_NO_THROW(dds::load_qos_profiles(shipped)) << "the same file again is no change";
  const std::string other = write_file(scratch_dir("second") / "other-qos.xml", read_file(shipped));
  try {
    dds::load_qos_profiles(other);
    ADD_FAILURE() << "a second QoS file was taken";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("already runs on the QoS profiles of " + shipped), std::string::npos) << e.what();
  }
}

// What the running service offers, as discovered: its rc/graph writer's and its rc/status writer's.
struct OfferedByTopic {
  std::mutex mutex;
  std::map<std::string, core::OfferedQos> offered;
  std::optional<core::OfferedQos> of(const std::string& topic) {
    std::lock_guard lock(mutex);
    const auto it = offered.find(topic);
    return it == offered.end() ? std::nullopt : std::optional(it->second);
  }
};

// A deployment file with only the one profile it changes: rc/graph's writer. The service reads it
// at start; the rest keeps the built-in QoS.
TEST(QosProfiles, ADeploymentFileTunesAServiceWithoutARebuild) {
  const int domain = 59;
  const std::string qos_file = write_file(scratch_dir("tune") / "tuned-qos.xml", R"(<?xml version="1.0" encoding="UTF-8" ?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <data_writer profile_name="rc/graph">
      <topic><historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos></topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>800000000</nanosec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>200000000</nanosec></announcement_period>
        </liveliness>
        <deadline><period><sec>2</sec><nanosec>500000000</nanosec></period></deadline>
      </qos>
    </data_writer>
  </profiles>
</dds>
)");
  util::ChildProcess service(ROADCAST_GRAPH_SERVICE,
                             {"--domain", std::to_string(domain), "--log-level", "warn", "--qos-profile", qos_file});
  OfferedByTopic discovered;  // before the participant: it outlives the discovery callbacks
  dds::DdsParticipant p(domain, ROADCAST_DEFAULT_DDS_PROFILE);
  p.on_writer_discovery([&](const dds::DiscoveredWriter& w) {
    std::lock_guard lock(discovered.mutex);
    if (!w.removed) discovered.offered[w.wire_topic] = w.qos;
  });
  const auto until = std::chrono::steady_clock::now() + 30s;
  while ((!discovered.of(core::kGraphTopic) || !discovered.of(core::kStatusTopic)) && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(10ms);
  }
  const auto graph = discovered.of(core::kGraphTopic);
  const auto status = discovered.of(core::kStatusTopic);
  ASSERT_TRUE(graph && status) << "roadcast-graph's writers were not discovered within 30 s";
  EXPECT_DOUBLE_EQ(graph->deadline_s, 2.5) << "rc/graph's own profile";
  EXPECT_DOUBLE_EQ(graph->liveliness_lease_s, 0.8);
  EXPECT_TRUE(graph->reliable);
  EXPECT_DOUBLE_EQ(status->liveliness_lease_s, 0.5) << "rc/status: the built-in QoS, the file having no profile for it";
  EXPECT_TRUE(status->transient_local);
  EXPECT_EQ(service.stop(5s), 0);
}

// The exit code and what the program said, for a start on that QoS file.
std::pair<int, std::string> graph_service_start(const std::string& qos_file, const fs::path& log) {
  util::ChildProcess service(ROADCAST_GRAPH_SERVICE, {"--domain", "59", "--qos-profile", qos_file}, log.string(), true);
  const std::optional<int> code = service.wait(30s);
  return {code ? *code : service.stop(1s), read_file(log)};
}

TEST(QosProfiles, AFileThatCannotBeLoadedStopsTheProgramBeforeItJoins) {
  const fs::path dir = scratch_dir("refused");
  const auto [missing_code, missing_said] = graph_service_start((dir / "absent.xml").string(), dir / "absent.log");
  EXPECT_NE(missing_code, 0);
  EXPECT_NE(missing_said.find("absent.xml: QoS profile file not found"), std::string::npos) << missing_said;

  const std::string broken = write_file(dir / "broken.xml", R"(<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"><profiles>
    <data_writer profile_name="rc/graph"><qos><reliability><kind>SOMETIMES</kind></reliability></qos></data_writer>
  </profiles></dds>)");
  const auto [broken_code, broken_said] = graph_service_start(broken, dir / "broken.log");
  EXPECT_NE(broken_code, 0);
  EXPECT_NE(broken_said.find("broken.xml: QoS profile file does not parse"), std::string::npos) << broken_said;
  EXPECT_EQ(broken_said.find("roadcast-graph on domain"), std::string::npos) << "it must not have started serving: " << broken_said;

  // A reader profile whose sample limit cannot apply: refused as a config is, before joining.
  auto reader_profile = [&](const std::string& name, const std::string& policy, const std::string& property) {
    return write_file(dir / (name + ".xml"), R"(<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"><profiles>
    <data_reader profile_name="rc/agents"><historyMemoryPolicy>)" +
                                                 policy + "</historyMemoryPolicy>" + property + "</data_reader></profiles></dds>");
  };
  const std::string limit_of = "<propertiesPolicy><properties><property><name>roadcast.max_sample_mb</name><value>";
  for (const auto& [name, file, said] : std::vector<std::tuple<std::string, std::string, std::string>>{
           {"unlimited", reader_profile("unlimited", "PREALLOCATED", ""), "a PREALLOCATED history needs the property"},
           {"unapplied",
            reader_profile("unapplied", "PREALLOCATED_WITH_REALLOC", limit_of + "8</value></property></properties></propertiesPolicy>"),
            "roadcast.max_sample_mb applies only to a PREALLOCATED historyMemoryPolicy"},
           {"nonsense", reader_profile("nonsense", "PREALLOCATED", limit_of + "8 MB</value></property></properties></propertiesPolicy>"),
            "roadcast.max_sample_mb = \"8 MB\": allowed a number of MB in (0, 4000]"}}) {
    const auto [code, log] = graph_service_start(file, dir / (name + ".log"));
    EXPECT_EQ(code, 78) << name << ": " << log;
    EXPECT_NE(log.find(name + ".xml: data_reader profile rc/agents: " + said), std::string::npos) << log;
    EXPECT_EQ(log.find("roadcast-graph on domain"), std::string::npos) << "it must not have started serving: " << log;
  }
}

}  // namespace
}  // namespace roadcast

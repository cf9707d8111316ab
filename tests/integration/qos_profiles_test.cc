// Endpoint QoS from XML profiles: the shipped file is the built-in QoS, a deployment's file tunes a
// running service's offered QoS without a rebuild, and a file that cannot be loaded stops a
// program before it joins the domain.
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include <gtest/gtest.h>

#include "dds/builtin_qos.h"
#include "dds/participant.h"
#include "dds/qos_profiles.h"
#include "util/child_process.h"

namespace roadcast {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using eprosima::fastrtps::types::ReturnCode_t;

const std::vector<std::string> kDataTopics = {core::kAgentsTopic, core::kBehaviorTopic, core::kLoadProbeTopic};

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
  // two forecasts, Autoware's objects), which keep their last 2 and are otherwise the data kind's.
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
    EXPECT_TRUE(p.reader_qos(topic) == dds::builtin_reader_qos(dds::TopicKind::kData)) << topic << "'s reader";
  }
  // The values the README and the health contract promise.
  const auto data = dds::builtin_writer_qos(dds::TopicKind::kData);
  EXPECT_EQ(data.reliability().kind, eprosima::fastdds::dds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(data.history().depth, 32);
  EXPECT_DOUBLE_EQ(data.liveliness().lease_duration.to_ns() * 1e-9, 0.5);
  EXPECT_DOUBLE_EQ(data.deadline().period.to_ns() * 1e-9, 1.0);
  EXPECT_EQ(dds::builtin_writer_qos(dds::TopicKind::kStatus).durability().kind, eprosima::fastdds::dds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(dds::builtin_reader_qos(dds::TopicKind::kStatus).history().depth, 16);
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
  std::map<std::string, mcap::OfferedQos> offered;
  std::optional<mcap::OfferedQos> of(const std::string& topic) {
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
}

}  // namespace
}  // namespace roadcast

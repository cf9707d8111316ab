// The transport without a domain: the type names fastddsgen registers, the topic naming switch,
// a second DDS profile in one process refused rather than ignored, and an exception out of a
// callback on Fast DDS's receive or discovery thread caught and counted instead of ending the
// process.
#include <fastdds/rtps/builtin/data/WriterProxyData.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <gtest/gtest.h>

#include "dds/dds_profile.h"
#include "dds/program_options.h"
#include "dds/reader_listener.h"
#include "dds/writer_discovery.h"
#include "roadcast_dds/roadcastPubSubTypes.h"
#include "runtime/config_check.h"

namespace roadcast::dds {
namespace {

// fastddsgen -typeros2: every type registers under the name a ROS 2 node uses for it, which the
// ros2/ message package and other vendors' programs built from the IDL in ROS 2's layout match.
TEST(TypeSupport, EveryTopicTypeHasItsRos2Name) {
  EXPECT_EQ(::roadcast_msgs::msg::AgentFramePubSubType().getName(), std::string("roadcast_msgs::msg::dds_::AgentFrame_"));
  EXPECT_EQ(::roadcast_msgs::msg::TrafficGraphPubSubType().getName(), std::string("roadcast_msgs::msg::dds_::TrafficGraph_"));
  EXPECT_EQ(::roadcast_msgs::msg::SpectrumForecastPubSubType().getName(), std::string("roadcast_msgs::msg::dds_::SpectrumForecast_"));
  EXPECT_EQ(::roadcast_msgs::msg::TrajectoryForecastPubSubType().getName(), std::string("roadcast_msgs::msg::dds_::TrajectoryForecast_"));
  EXPECT_EQ(::roadcast_msgs::msg::BehaviorForecastPubSubType().getName(), std::string("roadcast_msgs::msg::dds_::BehaviorForecast_"));
  EXPECT_EQ(::roadcast_msgs::msg::ServiceStatusPubSubType().getName(), std::string("roadcast_msgs::msg::dds_::ServiceStatus_"));
  EXPECT_EQ(::roadcast_msgs::msg::LoadProbePubSubType().getName(), std::string("roadcast_msgs::msg::dds_::LoadProbe_"));
}

TEST(TopicNaming, Ros2NamesAreTheRtTopicsOfRoadcastAndTheSwitchIsChecked) {
  EXPECT_EQ(core::wire_topic_name(core::kTrajectoryForecastTopic, core::TopicNaming::kRos2), "rt/roadcast/trajectory_forecast");
  EXPECT_EQ(core::wire_topic_name(core::kLoadProbeTopic, core::TopicNaming::kRos2), "rt/roadcast/loadtest/probe");
  EXPECT_EQ(core::wire_topic_name(core::kAgentsTopic, core::TopicNaming::kNative), "rc/agents");
  EXPECT_EQ(core::wire_topic_name("elsewhere/topic", core::TopicNaming::kRos2), "elsewhere/topic") << "only RoadCast's own names move";
  ASSERT_EQ(::unsetenv("ROADCAST_TOPIC_NAMING"), 0);
  CommonOptions o;
  EXPECT_EQ(o.naming(), core::TopicNaming::kNative);
  EXPECT_EQ(o.naming(core::TopicNaming::kRos2), core::TopicNaming::kRos2) << "neither flag nor environment: the config's";
  ASSERT_EQ(::setenv("ROADCAST_TOPIC_NAMING", "ros2", 1), 0);
  EXPECT_EQ(o.naming(), core::TopicNaming::kRos2);
  o.topic_naming = "native";
  EXPECT_EQ(o.naming(core::TopicNaming::kRos2), core::TopicNaming::kNative) << "the flag before the environment and the config";
  o.topic_naming.clear();
  ASSERT_EQ(::setenv("ROADCAST_TOPIC_NAMING", "ROS2", 1), 0);
  EXPECT_THROW(o.naming(), runtime::ConfigError);
  ::unsetenv("ROADCAST_TOPIC_NAMING");
}

// Fast DDS keeps the first profile of a name a process loads and would ignore a second file
// silently: the second is refused, with both named.
TEST(DdsProfile, ASecondProfileInOneProcessIsRefused) {
  const std::string loopback = ROADCAST_SOURCE_DIR "/deploy/dds/roadcast-loopback.xml";
  const std::string shm = ROADCAST_SOURCE_DIR "/deploy/dds/roadcast-shm.xml";
  EXPECT_NO_THROW(load_dds_profile(loopback));
  EXPECT_NO_THROW(load_dds_profile(loopback)) << "the same one again is fine";
  try {
    load_dds_profile(shm);
    FAIL() << "a second profile was taken";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("roadcast-loopback.xml"), std::string::npos) << e.what();
  }
  // Secured participants take a profile of their own name, so both kinds live in one process.
  const std::string secure = ROADCAST_SOURCE_DIR "/deploy/dds/roadcast-secure-loopback.xml";
  EXPECT_NO_THROW(load_dds_profile(secure, true));
  EXPECT_THROW(load_dds_profile(shm, true), std::runtime_error) << "one profile for secured participants too";
}

TEST(DdsProfile, APlainProfileIsRefusedForAKeystoreAndASecureOneWithout) {
  const auto message = [](const std::string& file, bool secure) {
    // Fast DDS keeps every profile a process loaded: forget them, so each file is judged alone.
    eprosima::fastrtps::xmlparser::XMLProfileManager::DeleteInstance();
    try {
      load_dds_profile_file(ROADCAST_SOURCE_DIR "/deploy/dds/" + file, secure);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("roadcast-secure-loopback.xml", false).find("a secure DDS profile, and no keystore given"), std::string::npos);
  EXPECT_NE(message("roadcast-shm.xml", true).find("roadcast-shm.xml: a keystore needs a secure DDS profile"), std::string::npos);
  EXPECT_EQ(message("roadcast-secure-loopback.xml", true), "");
}

TEST(ReaderListener, ACallbackThatThrowsIsCountedAndTheNextOneStillRuns) {
  int calls = 0;
  ReaderListener listener("rc/agents", {[&] {
                                          if (++calls == 1) throw std::bad_alloc();
                                        },
                                        [](int, int) { throw std::runtime_error("liveliness"); },
                                        {},
                                        {}});
  listener.on_data_available(nullptr);
  EXPECT_EQ(listener.failures(), 1u);
  listener.on_data_available(nullptr);
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(listener.failures(), 1u);
  listener.on_liveliness_changed(nullptr, {});
  EXPECT_EQ(listener.failures(), 2u);
  listener.on_requested_deadline_missed(nullptr, {});  // no callback: nothing to run
  EXPECT_EQ(listener.failures(), 2u);
}

TEST(WriterDiscoveryListener, ACallbackThatThrowsOnTheDiscoveryThreadIsCounted) {
  int calls = 0;
  WriterDiscoveryListener listener([&](const DiscoveredWriter& w) {
    if (++calls == 1) throw std::bad_alloc();
    EXPECT_FALSE(w.removed);
  });
  const eprosima::fastrtps::rtps::WriterProxyData data(4, 1);
  listener.on_publisher_discovery(nullptr, eprosima::fastrtps::rtps::WriterDiscoveryInfo(data));
  EXPECT_EQ(listener.failures(), 1u);
  listener.on_publisher_discovery(nullptr, eprosima::fastrtps::rtps::WriterDiscoveryInfo(data));
  EXPECT_EQ(calls, 2);
  EXPECT_EQ(listener.failures(), 1u);
}

}  // namespace
}  // namespace roadcast::dds

#include "dds/qos_profiles.h"

#include <cstdlib>
#include <filesystem>
#include <iterator>
#include <stdexcept>
#include <vector>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <spdlog/spdlog.h>

#include "core/topic_names.h"
#include "dds/profile_file_once.h"
#include "dds/reader_sample_limit.h"
#include "runtime/installed_paths.h"

namespace roadcast::dds {

using eprosima::fastrtps::types::ReturnCode_t;

const char* writer_profile(TopicKind kind) { return kind == TopicKind::kStatus ? "roadcast_status_writer" : "roadcast_data_writer"; }
const char* reader_profile(TopicKind kind) { return kind == TopicKind::kStatus ? "roadcast_status_reader" : "roadcast_data_reader"; }

std::string default_qos_profile_path() {
  if (const char* env = std::getenv("ROADCAST_QOS_PROFILE"); env != nullptr && *env != '\0') return env;
  return runtime::data_file("dds/roadcast-qos.xml");
}

namespace {

// The sample limits of the reader profiles RoadCast's own topics take, checked as the file is
// loaded, before the participant joins (a profile for any other topic is checked as its reader is made).
void check_reader_sample_limits(const std::string& path) {
  using eprosima::fastrtps::xmlparser::XMLP_ret;
  using eprosima::fastrtps::xmlparser::XMLProfileManager;
  std::vector<std::string> profiles = {reader_profile(TopicKind::kData), reader_profile(TopicKind::kStatus)};
  profiles.insert(profiles.end(), std::begin(core::kTopics), std::end(core::kTopics));
  for (const std::string& name : profiles) {
    eprosima::fastrtps::SubscriberAttributes attributes;
    if (XMLProfileManager::fillSubscriberAttributes(name, attributes, false) != XMLP_ret::XML_OK) continue;
    max_sample_bytes(attributes.historyMemoryPolicy, attributes.properties, path + ": data_reader profile " + name);
  }
}

}  // namespace

void load_qos_profiles(const std::string& path) {
  load_profile_file_once("QoS profiles", path, [&] {
    if (!std::filesystem::is_regular_file(path)) throw std::runtime_error(path + ": QoS profile file not found");
    if (eprosima::fastdds::dds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(path) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error(path + ": QoS profile file does not parse (see the XMLPARSER errors above)");
    }
    check_reader_sample_limits(path);
    spdlog::info("endpoint QoS from {}", path);
  });
}

namespace {

// The first of the topic's own profile and its kind's that the loaded files have, else `builtin`.
template <typename Qos, typename Lookup>
Qos profile_qos(const std::string& topic, const char* kind_profile, Qos builtin, Lookup lookup) {
  for (const std::string& name : {topic, std::string(kind_profile)}) {
    Qos qos;
    if (lookup(name, qos) == ReturnCode_t::RETCODE_OK) {
      spdlog::debug("{}: QoS profile {}", topic, name);
      return qos;
    }
  }
  spdlog::debug("{}: built-in QoS (no profile {} nor {})", topic, topic, kind_profile);
  return builtin;
}

}  // namespace

eprosima::fastdds::dds::DataWriterQos writer_qos(const eprosima::fastdds::dds::Publisher& publisher, const std::string& native_topic) {
  const TopicKind kind = topic_kind(native_topic);
  return profile_qos(native_topic, writer_profile(kind), builtin_writer_qos(kind),
                     [&](const std::string& name, auto& qos) { return publisher.get_datawriter_qos_from_profile(name, qos); });
}

eprosima::fastdds::dds::DataReaderQos reader_qos(const eprosima::fastdds::dds::Subscriber& subscriber, const std::string& native_topic) {
  const TopicKind kind = topic_kind(native_topic);
  return profile_qos(native_topic, reader_profile(kind), builtin_reader_qos(kind),
                     [&](const std::string& name, auto& qos) { return subscriber.get_datareader_qos_from_profile(name, qos); });
}

}  // namespace roadcast::dds

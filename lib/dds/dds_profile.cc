#include "dds/dds_profile.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

namespace roadcast::dds {

std::string default_dds_profile_path() {
  if (const char* env = std::getenv("ROADCAST_DDS_PROFILE"); env != nullptr && *env != '\0') return env;
  return ROADCAST_DEFAULT_DDS_PROFILE;
}

void load_dds_profile(const std::string& path) {
  // Fast DDS keeps the first profile of a name a process loads: a second file would be ignored.
  static std::string loaded;
  if (!loaded.empty() && loaded != path) {
    throw std::runtime_error(path + ": this process already runs on the DDS profile " + loaded + " (one per process)");
  }
  load_dds_profile_file(path);
  loaded = path;
}

void load_dds_profile_file(const std::string& path) {
  using eprosima::fastdds::dds::DomainParticipantFactory;
  using eprosima::fastrtps::types::ReturnCode_t;
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error(path + ": DDS profile not found");
  auto* factory = DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_file(path) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error(path + ": DDS profile does not parse (see the XMLPARSER errors above)");
  }
  eprosima::fastdds::dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(kParticipantProfile, qos) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error(path + ": DDS profile has no participant profile '" + std::string(kParticipantProfile) + "'");
  }
}

}  // namespace roadcast::dds

#include "dds/dds_profile.h"

#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "dds/profile_file_once.h"
#include "runtime/config_check.h"
#include "runtime/installed_paths.h"
#include "security/identity_credentials.h"

namespace roadcast::dds {

std::string default_dds_profile_path(bool secure) {
  if (const char* env = std::getenv("ROADCAST_DDS_PROFILE"); env != nullptr && *env != '\0') return env;
  return runtime::data_file(secure ? "dds/roadcast-secure-loopback.xml" : "dds/roadcast-loopback.xml");
}

namespace {

security::Properties properties_of(const eprosima::fastdds::dds::DomainParticipantQos& qos) {
  security::Properties out;
  for (const auto& p : qos.properties().properties()) out.emplace_back(p.name(), p.value());
  return out;
}

runtime::ConfigError secure_without_keystore(const std::string& path) {
  return runtime::ConfigError(path + ": a secure DDS profile, and no keystore given (--keystore DIR or ROADCAST_KEYSTORE)");
}

}  // namespace

eprosima::fastdds::dds::DomainParticipantQos load_dds_profile(const std::string& path, bool secure) {
  load_profile_file_once(secure ? "DDS profile for secured participants" : "DDS profile", path,
                         [&] { load_dds_profile_file(path, secure); });
  eprosima::fastdds::dds::DomainParticipantQos qos;  // there and checked: the file's load found it
  eprosima::fastdds::dds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(participant_profile(secure), qos);
  return qos;
}

eprosima::fastdds::dds::DomainParticipantQos load_dds_profile_file(const std::string& path, bool secure) {
  using eprosima::fastdds::dds::DomainParticipantFactory;
  using eprosima::fastrtps::types::ReturnCode_t;
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error(path + ": DDS profile not found");
  auto* factory = DomainParticipantFactory::get_instance();
  if (factory->load_XML_profiles_file(path) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error(path + ": DDS profile does not parse (see the XMLPARSER errors above)");
  }
  eprosima::fastdds::dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(participant_profile(secure), qos) == ReturnCode_t::RETCODE_OK) {
    if (secure) {
      security::check_secure_profile(properties_of(qos), path);
    } else if (security::enables_security(properties_of(qos))) {
      throw secure_without_keystore(path);
    }
    return qos;
  }
  if (secure) {
    throw runtime::ConfigError(path + ": a keystore needs a secure DDS profile, with a participant profile '" + kSecureParticipantProfile +
                               "' (deploy/dds/roadcast-secure-loopback.xml is one)");
  }
  if (factory->get_participant_qos_from_profile(kSecureParticipantProfile, qos) == ReturnCode_t::RETCODE_OK)
    throw secure_without_keystore(path);
  throw std::runtime_error(path + ": DDS profile has no participant profile '" + std::string(kParticipantProfile) + "'");
}

}  // namespace roadcast::dds

#include "dds/participant.h"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include <spdlog/spdlog.h>

#include "core/config_check.h"
#include "dds/dds_profile.h"
#include "security/identity_credentials.h"

namespace roadcast::dds {

using namespace eprosima::fastdds::dds;

namespace {

security::Properties properties_of(const DomainParticipantQos& qos) {
  security::Properties out;
  for (const auto& p : qos.properties().properties()) out.emplace_back(p.name(), p.value());
  return out;
}

// Checks the identity's credentials whole and hands them to the profile's security plugins.
void add_credentials(DomainParticipantQos& qos, const std::string& profile_path, const ParticipantSecurity& s) {
  security::check_secure_profile(properties_of(qos), profile_path);
  for (const auto& [name, value] : security::credential_properties(security::checked_credentials(s.keystore, s.identity))) {
    qos.properties().properties().emplace_back(name, value);
  }
  spdlog::info("DDS Security on: identity {} of keystore {}", s.identity, s.keystore);
}

}  // namespace

DdsParticipant::DdsParticipant(int domain_id, const std::string& profile_path, const ParticipantSecurity& security) {
  load_dds_profile(profile_path, security.enabled());
  auto* factory = DomainParticipantFactory::get_instance();
  DomainParticipantQos qos;
  factory->get_participant_qos_from_profile(participant_profile(security.enabled()), qos);
  if (security.enabled()) {
    add_credentials(qos, profile_path, security);
    participant_ = factory->create_participant(domain_id, qos);
  } else {
    if (security::enables_security(properties_of(qos))) {
      throw core::ConfigError(profile_path + ": a secure DDS profile, and no keystore given (--keystore DIR or ROADCAST_KEYSTORE)");
    }
    participant_ = factory->create_participant_with_profile(domain_id, kParticipantProfile);
  }
  if (participant_ == nullptr) {
    throw std::runtime_error("cannot create a DDS participant on domain " + std::to_string(domain_id) + " with " + profile_path +
                             (security.enabled() ? " and identity " + security.identity + " (Fast DDS's security log above says why)" : ""));
  }
  publisher_ = participant_->create_publisher(PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) throw std::runtime_error("cannot create a DDS publisher or subscriber");
}

DdsParticipant::~DdsParticipant() {
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

Topic* DdsParticipant::topic(const std::string& name, TopicDataType* type) {
  TypeSupport support(type);  // owns `type` from here on
  if (const auto it = topics_.find(name); it != topics_.end()) return it->second;
  support->auto_fill_type_information(false);
  support->auto_fill_type_object(false);
  if (support.register_type(participant_) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("cannot register DDS type " + support.get_type_name());
  }
  Topic* t = participant_->create_topic(name, support.get_type_name(), TOPIC_QOS_DEFAULT);
  if (t == nullptr) throw std::runtime_error("cannot create DDS topic " + name);
  topics_[name] = t;
  return t;
}

}  // namespace roadcast::dds

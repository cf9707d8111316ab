#include "dds/participant.h"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include <spdlog/spdlog.h>

#include "dds/dds_profile.h"
#include "dds/fastdds_log.h"
#include "dds/reader_sample_limit.h"
#include "security/identity_credentials.h"
#include "security/keystore_check.h"

namespace roadcast::dds {

using namespace eprosima::fastdds::dds;

DdsParticipant::DdsParticipant(int domain_id, const std::string& profile_path, const ParticipantSecurity& security,
                               core::TopicNaming naming, const std::string& qos_profile_path)
    : naming_(naming) {
  route_fastdds_log();
  DomainParticipantQos qos = load_dds_profile(profile_path, security.enabled());
  load_qos_profiles(qos_profile_path);
  auto* factory = DomainParticipantFactory::get_instance();
  if (security.enabled()) {
    // The identity's credentials, checked whole, handed to the profile's security plugins.
    const security::IdentityCredentials credentials = security::checked_credentials(security.keystore, security.identity);
    for (const auto& [name, value] : security::credential_properties(credentials)) qos.properties().properties().emplace_back(name, value);
    spdlog::info("DDS Security on: identity {} of keystore {}", security.identity, security.keystore);
    certificate_expiring_ = security::expiring_within(credentials.certificate, kCertificateWarning_s);
    if (certificate_expiring_) {
      spdlog::warn("the certificate of identity {} expires on {}, within 30 days: issue a new one (roadcast-keystore)", security.identity,
                   *certificate_expiring_);
    }
    participant_ = factory->create_participant(domain_id, qos);
  } else {
    participant_ = factory->create_participant_with_profile(domain_id, kParticipantProfile);
  }
  if (participant_ == nullptr) {
    throw std::runtime_error(
        "cannot create a DDS participant on domain " + std::to_string(domain_id) + " with " + profile_path +
        (security.enabled() ? " and identity " + security.identity + " (Fast DDS's security log above says why)" : ""));
  }
  publisher_ = participant_->create_publisher(PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(SUBSCRIBER_QOS_DEFAULT);
  if (publisher_ == nullptr || subscriber_ == nullptr) throw std::runtime_error("cannot create a DDS publisher or subscriber");
}

DdsParticipant::~DdsParticipant() {
  if (participant_ == nullptr) return;
  participant_->set_listener(nullptr);
  participant_->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

void DdsParticipant::on_writer_discovery(std::function<void(const DiscoveredWriter&)> on_writer) {
  if (discovery_) throw std::logic_error("a participant's writer discovery is heard once");
  discovery_ = std::make_unique<WriterDiscoveryListener>(std::move(on_writer));
  // No status: discovery callbacks reach a participant's listener whatever its mask.
  participant_->set_listener(discovery_.get(), StatusMask::none());
}

Topic* DdsParticipant::topic(const std::string& name, TopicDataType* type) {
  TypeSupport support(type);  // owns `type` from here on
  if (const auto it = topics_.find(name); it != topics_.end()) return it->second;
  support->auto_fill_type_information(false);
  support->auto_fill_type_object(false);
  if (naming_ == core::TopicNaming::kRos2) support->m_isGetKeyDefined = false;  // ROS 2's endpoints are unkeyed
  if (support.register_type(participant_) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error("cannot register DDS type " + support.get_type_name());
  }
  const std::string wire_name = core::wire_topic_name(name, naming_);
  Topic* t = participant_->create_topic(wire_name, support.get_type_name(), TOPIC_QOS_DEFAULT);
  if (t == nullptr) throw std::runtime_error("cannot create DDS topic " + wire_name);
  topics_[name] = t;
  return t;
}

DataReader* DdsParticipant::create_reader(const std::string& name, TopicDataType* type, const DataReaderQos& qos) {
  Topic* t = topic(name, type);
  const std::optional<std::uint32_t> limit = max_sample_bytes(qos, "the reader on " + name);
  TypeSupport registered = participant_->find_type(t->get_type_name());
  // The reader's history takes its payload size from the type as the reader is made; the type is
  // put back at once, as it must equal fastddsgen's for the type's other topics to register.
  std::lock_guard lock(type_size_mutex_);
  const std::uint32_t type_size = registered->m_typeSize;
  if (limit) registered->m_typeSize = *limit;
  DataReader* reader = subscriber_->create_datareader(t, qos);
  registered->m_typeSize = type_size;
  if (reader == nullptr) throw std::runtime_error("cannot create a DDS reader on " + name);
  if (limit) spdlog::debug("{}: samples over {} bytes are dropped before they are assembled", name, *limit);
  return reader;
}

}  // namespace roadcast::dds

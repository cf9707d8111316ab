#include "dds/participant.h"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include "dds/dds_profile.h"

namespace roadcast::dds {

using namespace eprosima::fastdds::dds;

DdsParticipant::DdsParticipant(int domain_id, const std::string& profile_path) {
  load_dds_profile(profile_path);
  participant_ = DomainParticipantFactory::get_instance()->create_participant_with_profile(domain_id, kParticipantProfile);
  if (participant_ == nullptr) {
    throw std::runtime_error("cannot create a DDS participant on domain " + std::to_string(domain_id) + " with " + profile_path);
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

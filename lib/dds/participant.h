// A DomainParticipant on the RoadCast profile, with typed writers and readers. The only place
// (with the rest of lib/dds) that includes Fast DDS.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "core/topic_names.h"
#include "dds/dds_profile.h"
#include "dds/guarded_type_support.h"
#include "dds/qos_profiles.h"
#include "dds/reader_listener.h"
#include "dds/writer_discovery.h"
#include "dds/writer_match_log.h"

namespace roadcast::dds {

class DdsParticipant {
 public:
  // Loads the profile and the endpoint QoS profiles (fatal when either cannot be), then joins
  // `domain_id` with the profile. With a keystore,
  // first checks the identity's credentials whole and adds them to the profile, which must name
  // the security plugins (security::check_secure_profile); without one, a profile that turns
  // security on is refused. Every refusal throws (runtime::ConfigError for the credentials and the
  // profile's kind) naming the file and the reason. Its topics are named on the wire as `naming` says.
  DdsParticipant(int domain_id, const std::string& profile_path, const ParticipantSecurity& security = {},
                 core::TopicNaming naming = core::TopicNaming::kNative, const std::string& qos_profile_path = default_qos_profile_path());
  ~DdsParticipant();
  DdsParticipant(const DdsParticipant&) = delete;
  DdsParticipant& operator=(const DdsParticipant&) = delete;

  // The topic of that native name (rc/...), on the wire in the participant's naming, its type
  // registered on first use (without type information, which other vendors' DDS rejects; unkeyed
  // under ROS 2's naming).
  eprosima::fastdds::dds::Topic* topic(const std::string& name, eprosima::fastdds::dds::TopicDataType* type);
  // A reader on that topic (native name) with `qos`, its payloads sized by the QoS's sample limit
  // (dds/reader_sample_limit.h: a sample over it is dropped before it is assembled); throws
  // runtime::ConfigError when that limit is set wrong, std::runtime_error when Fast DDS refuses.
  eprosima::fastdds::dds::DataReader* create_reader(const std::string& topic, eprosima::fastdds::dds::TopicDataType* type,
                                                    const eprosima::fastdds::dds::DataReaderQos& qos);
  // From now on `on_writer` hears of every writer discovered on the domain (and of each leaving),
  // on Fast DDS's discovery thread. Once per participant; whatever it uses must outlive this.
  void on_writer_discovery(std::function<void(const DiscoveredWriter&)> on_writer);
  // The QoS of a writer or reader on that topic (native name) from the QoS profiles (dds/qos_profiles.h).
  eprosima::fastdds::dds::DataWriterQos writer_qos(const std::string& topic) const { return dds::writer_qos(*publisher_, topic); }
  eprosima::fastdds::dds::DataReaderQos reader_qos(const std::string& topic) const { return dds::reader_qos(*subscriber_, topic); }
  eprosima::fastdds::dds::Publisher* publisher() const { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() const { return subscriber_; }
  // Secured: when the identity's certificate expires, if within kCertificateWarning_s of the start
  // (logged then, and counted on rc/status as certificate_expiring).
  const std::optional<std::string>& certificate_expiring() const { return certificate_expiring_; }
  static constexpr std::int64_t kCertificateWarning_s = 30 * 86400;

 private:
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::optional<std::string> certificate_expiring_;
  core::TopicNaming naming_;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::mutex type_size_mutex_;  // a reader's creation sizes its type for a moment
  std::unique_ptr<WriterDiscoveryListener> discovery_;
};

// Waits until `matched()` reaches `count`; false on timeout. Discovery takes from milliseconds to
// seconds on a busy host, so tests and tools wait for the match, never a fixed time.
template <typename Endpoint>
bool wait_for_matched(const Endpoint& e, int count, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (e.matched() < count) {
    if (std::chrono::steady_clock::now() >= end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

// A writer whose readers matching and leaving are logged (dds/writer_match_log.h).
template <typename T, typename PubSubType>
class Writer {
 public:
  Writer(DdsParticipant& p, const std::string& topic, const eprosima::fastdds::dds::DataWriterQos& qos)
      : publisher_(p.publisher()),
        match_log_(std::make_unique<WriterMatchLog>(topic)),
        writer_(publisher_->create_datawriter(p.topic(topic, new GuardedTypeSupport<PubSubType>()), qos, match_log_.get(),
                                              eprosima::fastdds::dds::StatusMask::publication_matched())) {
    if (writer_ == nullptr) throw std::runtime_error("cannot create a DDS writer on " + topic);
  }
  // With the topic's QoS from the profiles.
  Writer(DdsParticipant& p, const std::string& topic) : Writer(p, topic, p.writer_qos(topic)) {}
  // Deletes the DataWriter before its listener, as ~Reader does.
  ~Writer() {
    writer_->set_listener(nullptr);
    publisher_->delete_datawriter(writer_);
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;
  bool write(T& sample) { return writer_->write(&sample); }
  // Blocks until every matched reader acknowledged what was written, or the timeout.
  bool wait_for_acknowledgments(std::chrono::milliseconds timeout) {
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(static_cast<double>(timeout.count()) * 1e-3)) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }
  int matched() const {
    eprosima::fastdds::dds::PublicationMatchedStatus s;
    writer_->get_publication_matched_status(s);
    return s.current_count;
  }

 private:
  eprosima::fastdds::dds::Publisher* publisher_;
  std::unique_ptr<WriterMatchLog> match_log_;
  eprosima::fastdds::dds::DataWriter* writer_;
};

template <typename T, typename PubSubType>
class Reader {
 public:
  Reader(DdsParticipant& p, const std::string& topic, const eprosima::fastdds::dds::DataReaderQos& qos)
      : subscriber_(p.subscriber()), reader_(p.create_reader(topic, new GuardedTypeSupport<PubSubType>(), qos)) {}
  // With the topic's QoS from the profiles.
  Reader(DdsParticipant& p, const std::string& topic) : Reader(p, topic, p.reader_qos(topic)) {}
  // Deletes the DataReader before its listener: Fast DDS may be inside a callback as the listener
  // is unset, and deleting the reader waits for that callback to end.
  ~Reader() {
    reader_->set_listener(nullptr);
    subscriber_->delete_datareader(reader_);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;
  // From now on the events' callbacks run on Fast DDS's receive thread; `data` whenever samples
  // arrive (and once now, for those already waiting), to take them. Whatever they use must outlive
  // this reader. An exception out of a callback is caught there (ReaderListener).
  // Once per reader: a listener Fast DDS may be calling cannot be replaced safely.
  void listen(ReaderEvents events) {
    using eprosima::fastdds::dds::StatusMask;
    if (listener_) throw std::logic_error("a reader listens once");
    listener_ = std::make_unique<ReaderListener>(reader_->get_topicdescription()->get_name(), std::move(events));
    reader_->set_listener(listener_.get(), StatusMask::data_available()
                                               << StatusMask::liveliness_changed() << StatusMask::requested_deadline_missed()
                                               << StatusMask::requested_incompatible_qos());
    listener_->on_data_available(reader_);
  }
  void on_data(std::function<void()> data) { listen({std::move(data), {}, {}, {}}); }
  // The callbacks that threw (each counted and logged by the listener, which goes on listening).
  std::uint64_t callback_failures() const { return listener_ ? listener_->failures() : 0; }
  // True when a sample is waiting; returns after `timeout` otherwise.
  bool wait(std::chrono::milliseconds timeout) {
    return reader_->wait_for_unread_message(eprosima::fastrtps::Duration_t(static_cast<double>(timeout.count()) * 1e-3));
  }
  // Takes the next sample with valid data into `sample`; false when none is left.
  bool take(T& sample) {
    std::int64_t source_timestamp_ns = 0;
    return take(sample, source_timestamp_ns);
  }
  // The same, with the time its writer stamped it with when writing it (the writer's clock).
  bool take(T& sample, std::int64_t& source_timestamp_ns) {
    eprosima::fastdds::dds::SampleInfo info;
    while (reader_->take_next_sample(&sample, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      source_timestamp_ns = info.source_timestamp.to_ns();
      return true;
    }
    return false;
  }
  int matched() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus s;
    reader_->get_subscription_matched_status(s);
    return s.current_count;
  }

 private:
  eprosima::fastdds::dds::Subscriber* subscriber_;
  eprosima::fastdds::dds::DataReader* reader_;
  std::unique_ptr<ReaderListener> listener_;
};

}  // namespace roadcast::dds

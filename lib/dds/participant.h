// A DomainParticipant on the RoadCast profile, with typed writers and readers. The only place
// (with the rest of lib/dds) that includes Fast DDS.
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

namespace roadcast::dds {

class DdsParticipant {
 public:
  // Loads the profile (fatal when it cannot be), then joins `domain_id` with it.
  DdsParticipant(int domain_id, const std::string& profile_path);
  ~DdsParticipant();
  DdsParticipant(const DdsParticipant&) = delete;
  DdsParticipant& operator=(const DdsParticipant&) = delete;

  // The topic of that name, its type registered on first use (without type information, which
  // other vendors' DDS rejects).
  eprosima::fastdds::dds::Topic* topic(const std::string& name, eprosima::fastdds::dds::TopicDataType* type);
  eprosima::fastdds::dds::Publisher* publisher() const { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() const { return subscriber_; }

 private:
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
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

template <typename T, typename PubSubType>
class Writer {
 public:
  Writer(DdsParticipant& p, const std::string& topic, const eprosima::fastdds::dds::DataWriterQos& qos)
      : writer_(p.publisher()->create_datawriter(p.topic(topic, new PubSubType()), qos)) {
    if (writer_ == nullptr) throw std::runtime_error("cannot create a DDS writer on " + topic);
  }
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
  eprosima::fastdds::dds::DataWriter* writer_;
};

// Calls back from Fast DDS's receive thread when data arrives.
class DataCallback : public eprosima::fastdds::dds::DataReaderListener {
 public:
  explicit DataCallback(std::function<void()> on_data) : on_data_(std::move(on_data)) {}
  void on_data_available(eprosima::fastdds::dds::DataReader*) override { on_data_(); }

 private:
  std::function<void()> on_data_;
};

template <typename T, typename PubSubType>
class Reader {
 public:
  Reader(DdsParticipant& p, const std::string& topic, const eprosima::fastdds::dds::DataReaderQos& qos)
      : reader_(p.subscriber()->create_datareader(p.topic(topic, new PubSubType()), qos)) {
    if (reader_ == nullptr) throw std::runtime_error("cannot create a DDS reader on " + topic);
  }
  ~Reader() {
    if (callback_) reader_->set_listener(nullptr);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;
  // From now on `on_data` runs on Fast DDS's receive thread whenever samples arrive (and once now,
  // for those already waiting); it is to take them. Whatever it uses must outlive this reader.
  void on_data(std::function<void()> on_data) {
    callback_ = std::make_unique<DataCallback>(std::move(on_data));
    reader_->set_listener(callback_.get(), eprosima::fastdds::dds::StatusMask::data_available());
    callback_->on_data_available(reader_);
  }
  // True when a sample is waiting; returns after `timeout` otherwise.
  bool wait(std::chrono::milliseconds timeout) {
    return reader_->wait_for_unread_message(eprosima::fastrtps::Duration_t(static_cast<double>(timeout.count()) * 1e-3));
  }
  // Takes the next sample with valid data into `sample`; false when none is left.
  bool take(T& sample) {
    eprosima::fastdds::dds::SampleInfo info;
    while (reader_->take_next_sample(&sample, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) return true;
    }
    return false;
  }
  int matched() const {
    eprosima::fastdds::dds::SubscriptionMatchedStatus s;
    reader_->get_subscription_matched_status(s);
    return s.current_count;
  }

 private:
  eprosima::fastdds::dds::DataReader* reader_;
  std::unique_ptr<DataCallback> callback_;
};

}  // namespace roadcast::dds

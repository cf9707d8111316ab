// A reader of one topic on its own thread for the whole load test: every sample is handed, with
// its receipt time (wall clock, the clock of the source stamps) and serialized size, to the
// callback. Readers outlive the cases, so no case waits for rediscovery of the load test itself.
#pragma once

#include <atomic>
#include <functional>
#include <thread>

#include "core/wall_clock.h"
#include "dds/participant.h"
#include "dds/status_publisher.h"

namespace roadcast::loadtest {

template <typename T, typename PubSubType>
class TopicRecorder {
 public:
  using Callback = std::function<void(const T& sample, std::int64_t received_ns, std::uint64_t bytes)>;

  TopicRecorder(dds::DdsParticipant& participant, const std::string& topic, const eprosima::fastdds::dds::DataReaderQos& qos,
                Callback on_sample)
      : reader_(participant, topic, qos), on_sample_(std::move(on_sample)), thread_([this] { loop(); }) {}
  ~TopicRecorder() {
    stop_ = true;
    thread_.join();
  }
  TopicRecorder(const TopicRecorder&) = delete;
  TopicRecorder& operator=(const TopicRecorder&) = delete;

  int matched() const { return reader_.matched(); }

 private:
  void loop() {
    PubSubType type;
    T sample;
    while (!stop_) {
      reader_.wait(std::chrono::milliseconds(50));
      while (!stop_ && reader_.take(sample)) {
        const std::int64_t now = core::wall_clock_ns();
        on_sample_(sample, now, type.getSerializedSizeProvider(&sample)());
      }
    }
  }

  dds::Reader<T, PubSubType> reader_;
  Callback on_sample_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace roadcast::loadtest

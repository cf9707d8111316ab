// What a reader hears on Fast DDS's receive thread, handed to the program's callbacks, each run
// guarded (dds/guarded_callback.h: what it throws is caught, counted and logged, and the listener
// goes on; the samples the callback had not yet taken are taken at the next arrival).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include <fastdds/dds/subscriber/DataReaderListener.hpp>

namespace roadcast::dds {

// What a reader can hear besides data, each on Fast DDS's receive thread: its writers' liveliness
// (how many are alive and not, after a change) and its requested deadline missed (how many times
// in all). Any of the three may be empty.
struct ReaderEvents {
  std::function<void()> data;
  std::function<void(int alive, int not_alive)> liveliness;
  std::function<void(std::uint64_t missed_total)> deadline_missed;
  // A writer on the topic offers less than this reader requests (a longer lease or deadline, ...):
  // they do not match. The id names the QoS policy (Fast DDS's QosPolicyId_t).
  std::function<void(int policy_id)> incompatible_qos;
};

class ReaderListener : public eprosima::fastdds::dds::DataReaderListener {
 public:
  ReaderListener(std::string topic, ReaderEvents events) : topic_(std::move(topic)), events_(std::move(events)) {}
  void on_data_available(eprosima::fastdds::dds::DataReader*) override;
  void on_liveliness_changed(eprosima::fastdds::dds::DataReader*, const eprosima::fastdds::dds::LivelinessChangedStatus& s) override;
  void on_requested_deadline_missed(eprosima::fastdds::dds::DataReader*,
                                    const eprosima::fastdds::dds::RequestedDeadlineMissedStatus& s) override;
  void on_requested_incompatible_qos(eprosima::fastdds::dds::DataReader*,
                                     const eprosima::fastdds::dds::RequestedIncompatibleQosStatus& s) override;

  // Callbacks that threw, so far.
  std::uint64_t failures() const { return failures_.load(); }

 private:
  // Runs the callback; counts and logs what it throws.
  void guarded(const char* event, const std::function<void()>& callback);

  std::string topic_;
  ReaderEvents events_;
  std::atomic<std::uint64_t> failures_{0};
};

}  // namespace roadcast::dds

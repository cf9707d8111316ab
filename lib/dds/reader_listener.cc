#include "dds/reader_listener.h"

#include "dds/guarded_callback.h"

namespace roadcast::dds {

void ReaderListener::guarded(const char* event, const std::function<void()>& callback) { run_guarded(topic_, event, failures_, callback); }

void ReaderListener::on_data_available(eprosima::fastdds::dds::DataReader*) {
  if (events_.data) guarded("taking a sample", events_.data);
}

void ReaderListener::on_liveliness_changed(eprosima::fastdds::dds::DataReader*, const eprosima::fastdds::dds::LivelinessChangedStatus& s) {
  if (events_.liveliness) guarded("a liveliness change", [&] { events_.liveliness(s.alive_count, s.not_alive_count); });
}

void ReaderListener::on_requested_deadline_missed(eprosima::fastdds::dds::DataReader*,
                                                  const eprosima::fastdds::dds::RequestedDeadlineMissedStatus& s) {
  if (events_.deadline_missed) guarded("a missed deadline", [&] { events_.deadline_missed(static_cast<std::uint64_t>(s.total_count)); });
}

void ReaderListener::on_requested_incompatible_qos(eprosima::fastdds::dds::DataReader*,
                                                   const eprosima::fastdds::dds::RequestedIncompatibleQosStatus& s) {
  if (events_.incompatible_qos) guarded("an incompatible QoS", [&] { events_.incompatible_qos(static_cast<int>(s.last_policy_id)); });
}

}  // namespace roadcast::dds

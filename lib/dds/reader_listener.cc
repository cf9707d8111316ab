#include "dds/reader_listener.h"

#include <spdlog/spdlog.h>

#include "runtime/log_limiter.h"
#include "util/printable.h"

namespace roadcast::dds {
namespace {

// One for all the process's readers: the reason is the topic's.
runtime::LogLimiter& failure_log() {
  static runtime::LogLimiter log;
  return log;
}

}  // namespace

void ReaderListener::guarded(const char* event, const std::function<void()>& callback) {
  std::string what;
  try {
    callback();
    return;
  } catch (const std::exception& e) {
    what = e.what();
  } catch (...) {
    what = "an exception of unknown type";
  }
  ++failures_;
  if (auto left_out = failure_log().admit(topic_)) {
    spdlog::error("{} on {} failed (internal_error): {}{}", event, topic_, util::printable(what, 256),
                  runtime::LogLimiter::left_out(*left_out));
  }
}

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

#include "dds/builtin_qos.h"

#include "core/topic_names.h"
#include "dds/reader_sample_limit.h"

namespace roadcast::dds {

using namespace eprosima::fastdds::dds;
using eprosima::fastrtps::Duration_t;

namespace {

constexpr int kDataHistoryDepth = 32;
constexpr int kStatusReaderDepth = 16;
constexpr int kStatusReaderInstances = 256;
constexpr double kLivelinessLease_s = 0.5;
constexpr double kDataDeadline_s = 1.0;
constexpr double kDataSampleLimit_mb = 64;
constexpr double kStatusSampleLimit_mb = 1;

template <typename Qos>
Qos with(DurabilityQosPolicyKind durability, int depth) {
  Qos qos;
  qos.reliability().kind = RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = durability;
  qos.history().kind = KEEP_LAST_HISTORY_QOS;
  qos.history().depth = depth;
  return qos;
}

DurabilityQosPolicyKind durability_of(TopicKind kind) {
  return kind == TopicKind::kStatus ? TRANSIENT_LOCAL_DURABILITY_QOS : VOLATILE_DURABILITY_QOS;
}

}  // namespace

TopicKind topic_kind(const std::string& native_topic) { return native_topic == core::kStatusTopic ? TopicKind::kStatus : TopicKind::kData; }

DataWriterQos builtin_writer_qos(TopicKind kind) {
  DataWriterQos qos = with<DataWriterQos>(durability_of(kind), kind == TopicKind::kStatus ? 1 : kDataHistoryDepth);
  // AUTOMATIC liveliness, asserted three times a lease (Fast DDS asks for less than 0.7 lease).
  qos.liveliness().kind = AUTOMATIC_LIVELINESS_QOS;
  qos.liveliness().lease_duration = Duration_t(kLivelinessLease_s);
  qos.liveliness().announcement_period = Duration_t(kLivelinessLease_s / 3);
  if (kind == TopicKind::kData) qos.deadline().period = Duration_t(kDataDeadline_s);
  return qos;
}

DataReaderQos builtin_reader_qos(TopicKind kind) {
  const bool status = kind == TopicKind::kStatus;
  DataReaderQos qos = with<DataReaderQos>(durability_of(kind), status ? kStatusReaderDepth : kDataHistoryDepth);
  if (status) {  // keyed by service and instance: Fast DDS's default keeps 10 instances
    qos.resource_limits().max_instances = kStatusReaderInstances;
    qos.resource_limits().max_samples_per_instance = kStatusReaderDepth;
    qos.resource_limits().max_samples = kStatusReaderInstances * kStatusReaderDepth;
  }
  return limiting_samples_to(qos, status ? kStatusSampleLimit_mb : kDataSampleLimit_mb);
}

DataReaderQos requesting(DataReaderQos qos, double deadline_s, double liveliness_lease_s) {
  if (liveliness_lease_s > 0) {
    qos.liveliness().kind = AUTOMATIC_LIVELINESS_QOS;
    qos.liveliness().lease_duration = Duration_t(liveliness_lease_s);
  }
  if (deadline_s > 0) qos.deadline().period = Duration_t(deadline_s);
  return qos;
}

}  // namespace roadcast::dds

#include "dds/topics.h"

namespace roadcast::dds {

using namespace eprosima::fastdds::dds;

namespace {

template <typename Qos>
Qos with(Qos qos, DurabilityQosPolicyKind durability, int depth) {
  qos.reliability().kind = RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = durability;
  qos.history().kind = KEEP_LAST_HISTORY_QOS;
  qos.history().depth = depth;
  return qos;
}

// AUTOMATIC liveliness, asserted three times a lease (Fast DDS asks for less than 0.7 lease).
DataWriterQos with_liveliness(DataWriterQos qos, const config::HealthConfig& health) {
  qos.liveliness().kind = AUTOMATIC_LIVELINESS_QOS;
  qos.liveliness().lease_duration = eprosima::fastrtps::Duration_t(health.liveliness_lease_s());
  qos.liveliness().announcement_period = eprosima::fastrtps::Duration_t(health.liveliness_lease_s() / 3);
  return qos;
}

DataReaderQos with_requested_liveliness(DataReaderQos qos, double lease_s) {
  if (lease_s > 0) {
    qos.liveliness().kind = AUTOMATIC_LIVELINESS_QOS;
    qos.liveliness().lease_duration = eprosima::fastrtps::Duration_t(lease_s);
  }
  return qos;
}

}  // namespace

DataWriterQos data_writer_qos() { return with(DataWriterQos(), VOLATILE_DURABILITY_QOS, kDataHistoryDepth); }

DataWriterQos data_writer_qos(const config::HealthConfig& health, int history_depth) {
  DataWriterQos qos = with_liveliness(with(DataWriterQos(), VOLATILE_DURABILITY_QOS, history_depth), health);
  if (health.deadline_s() > 0) qos.deadline().period = eprosima::fastrtps::Duration_t(health.deadline_s());
  return qos;
}

DataReaderQos data_reader_qos(double deadline_s, double liveliness_lease_s) {
  DataReaderQos qos = with_requested_liveliness(with(DataReaderQos(), VOLATILE_DURABILITY_QOS, kDataHistoryDepth), liveliness_lease_s);
  if (deadline_s > 0) qos.deadline().period = eprosima::fastrtps::Duration_t(deadline_s);
  return qos;
}

DataWriterQos status_writer_qos(const config::HealthConfig& health) {
  return with_liveliness(with(DataWriterQos(), TRANSIENT_LOCAL_DURABILITY_QOS, 1), health);
}
DataReaderQos status_reader_qos(double liveliness_lease_s) {
  return with_requested_liveliness(with(DataReaderQos(), TRANSIENT_LOCAL_DURABILITY_QOS, kStatusReaderDepth), liveliness_lease_s);
}

}  // namespace roadcast::dds

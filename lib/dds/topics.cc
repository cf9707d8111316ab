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

constexpr int kDataDepth = 32;

}  // namespace

DataWriterQos data_writer_qos() { return with(DataWriterQos(), VOLATILE_DURABILITY_QOS, kDataDepth); }
DataReaderQos data_reader_qos() { return with(DataReaderQos(), VOLATILE_DURABILITY_QOS, kDataDepth); }
DataWriterQos status_writer_qos() { return with(DataWriterQos(), TRANSIENT_LOCAL_DURABILITY_QOS, 1); }
DataReaderQos status_reader_qos() { return with(DataReaderQos(), TRANSIENT_LOCAL_DURABILITY_QOS, 1); }

}  // namespace roadcast::dds

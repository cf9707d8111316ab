#include "dds/writer_discovery.h"

#include <limits>
#include <sstream>

#include <fastdds/rtps/builtin/data/WriterProxyData.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include "dds/guarded_callback.h"

namespace roadcast::dds {
namespace {

double seconds(const eprosima::fastrtps::Duration_t& d) {
  if (d == eprosima::fastrtps::c_TimeInfinite) return std::numeric_limits<double>::infinity();
  return static_cast<double>(d.seconds) + static_cast<double>(d.nanosec) * 1e-9;
}

}  // namespace

void WriterDiscoveryListener::on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*,
                                                     eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) {
  run_guarded("writer discovery", "a discovered writer", failures_, [&] { report(info); });
}

void WriterDiscoveryListener::report(const eprosima::fastrtps::rtps::WriterDiscoveryInfo& info) {
  using namespace eprosima::fastdds::dds;
  const auto& data = info.info;
  const auto& q = data.m_qos;
  DiscoveredWriter w;
  std::ostringstream guid;
  guid << data.guid();
  w.guid = guid.str();
  w.wire_topic = data.topicName().to_string();
  w.type_name = data.typeName().to_string();
  w.qos.reliable = q.m_reliability.kind == RELIABLE_RELIABILITY_QOS;
  w.qos.transient_local = q.m_durability.kind != VOLATILE_DURABILITY_QOS;
  w.qos.liveliness_manual_by_topic = q.m_liveliness.kind == MANUAL_BY_TOPIC_LIVELINESS_QOS;
  w.qos.deadline_s = seconds(q.m_deadline.period);
  w.qos.lifespan_s = seconds(q.m_lifespan.duration);
  w.qos.liveliness_lease_s = seconds(q.m_liveliness.lease_duration);
  w.removed = info.status == eprosima::fastrtps::rtps::WriterDiscoveryInfo::REMOVED_WRITER;
  on_writer_(w);
}

}  // namespace roadcast::dds

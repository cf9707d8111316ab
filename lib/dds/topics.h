// RoadCast's topics: names and QoS. The README's topic table says the same for users.
#pragma once

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "dds/topic_names.h"
#include "health_config.pb.h"

namespace roadcast::dds {


// Data topics: reliable, volatile, keep last 32 (a reader slower than its input loses the oldest
// frames, which counts as a drop, and never blocks the writer).
inline constexpr int kDataHistoryDepth = 32;
eprosima::fastdds::dds::DataWriterQos data_writer_qos();
// A service's data writer: the same, with the liveliness and deadline of its HealthConfig, keeping
// the last history_depth samples.
eprosima::fastdds::dds::DataWriterQos data_writer_qos(const config::HealthConfig& health, int history_depth = kDataHistoryDepth);
// Readers request no deadline and no liveliness unless asked (> 0), so they match every writer. A
// reader that requests a liveliness lease hears within it that a matched writer died (Fast DDS
// watches a writer only for a reader with a finite lease, and times it out by the reader's);
// it matches writers that offer that lease or a shorter one.
eprosima::fastdds::dds::DataReaderQos data_reader_qos(double deadline_s = 0.0, double liveliness_lease_s = 0.0);
// rc/status: reliable, transient local, each service instance's writer keeping its last status,
// so a monitor that starts late sees every service's latest status at once; a service's with its
// liveliness. Readers keep the last kStatusReaderDepth per instance: under ROS 2's naming the topic
// is unkeyed, one instance for all services, and that many is what keeps the statuses of several
// services that arrive together (as at a monitor's start) until they are taken.
inline constexpr int kStatusReaderDepth = 16;
eprosima::fastdds::dds::DataWriterQos status_writer_qos(const config::HealthConfig& health = {});
eprosima::fastdds::dds::DataReaderQos status_reader_qos(double liveliness_lease_s = 0.0);

}  // namespace roadcast::dds

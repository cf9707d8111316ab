// RoadCast's built-in endpoint QoS, per kind of topic: what an endpoint takes when the QoS profile
// file has no profile for it (dds/qos_profiles.h). Equal to the kind profiles of the shipped
// deploy/dds/roadcast-qos.xml, which says why each is as it is (QosProfiles.TheShippedFileIsTheBuiltInQos).
#pragma once

#include <string>

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace roadcast::dds {

// rc/status (kStatusTopic) is of the status kind; every other topic, the data kind.
enum class TopicKind { kData, kStatus };
TopicKind topic_kind(const std::string& native_topic);

// Data: reliable, volatile, keep last 32; writers offer AUTOMATIC liveliness with a 0.5 s lease
// (asserted three times a lease) and a 1 s deadline; readers drop a sample over 64 MB before it is
// assembled (dds/reader_sample_limit.h). Status: reliable, transient local, writers keeping their
// last 1 with the same liveliness and no deadline, readers their last 16 of each of up to 256 instances and samples up to 1 MB.
eprosima::fastdds::dds::DataWriterQos builtin_writer_qos(TopicKind kind);
eprosima::fastdds::dds::DataReaderQos builtin_reader_qos(TopicKind kind);

// `qos` requesting a deadline and a liveliness lease, each when > 0. Such a reader hears within
// the lease that a matched writer died (Fast DDS watches a writer only for a reader with a finite
// lease, and times it out by the reader's) and matches only writers that offer that lease and
// deadline or shorter ones.
eprosima::fastdds::dds::DataReaderQos requesting(eprosima::fastdds::dds::DataReaderQos qos, double deadline_s, double liveliness_lease_s);

}  // namespace roadcast::dds

// The endpoint QoS profiles every RoadCast program loads beside its transport profile
// (deploy/dds/roadcast-qos.xml is the shipped file and says what each profile is for), so that a
// deployment tunes depth, reliability, deadline and liveliness without a rebuild.
#pragma once

#include <string>

#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>

#include "dds/builtin_qos.h"

namespace roadcast::dds {

// The kind profiles: the data_writer and data_reader profiles of each topic kind.
const char* writer_profile(TopicKind kind);  // roadcast_data_writer, roadcast_status_writer
const char* reader_profile(TopicKind kind);  // roadcast_data_reader, roadcast_status_reader

// ROADCAST_QOS_PROFILE from the environment when set, else dds/roadcast-qos.xml of the data
// folder (runtime::data_file).
std::string default_qos_profile_path();

// Loads the file's profiles into Fast DDS. Throws std::runtime_error naming the file when it is
// absent or does not parse (Fast DDS alone would only log it and run on its own defaults), and
// when the process already loaded another one (Fast DDS keeps the first profile of a name).
void load_qos_profiles(const std::string& path);

// The QoS of an endpoint on `native_topic` (rc/graph, ...; the name under either topic naming):
// the file's profile named after the topic, else its kind's profile, else builtin_*_qos(kind).
eprosima::fastdds::dds::DataWriterQos writer_qos(const eprosima::fastdds::dds::Publisher& publisher, const std::string& native_topic);
eprosima::fastdds::dds::DataReaderQos reader_qos(const eprosima::fastdds::dds::Subscriber& subscriber, const std::string& native_topic);

}  // namespace roadcast::dds

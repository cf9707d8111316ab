// RoadCast's topics: names and QoS. The README's topic table says the same for users.
#pragma once

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace roadcast::dds {

inline constexpr const char* kAgentsTopic = "rc/agents";
inline constexpr const char* kGraphTopic = "rc/graph";
inline constexpr const char* kSpectrumForecastTopic = "rc/spectrum_forecast";
inline constexpr const char* kTrajectoryForecastTopic = "rc/trajectory_forecast";
inline constexpr const char* kBehaviorTopic = "rc/behavior";
inline constexpr const char* kStatusTopic = "rc/status";
// roadcast-loadtest's bare floor (LoadProbe), on the data topics' QoS.
inline constexpr const char* kLoadProbeTopic = "rc/loadtest/probe";

// Data topics: reliable, volatile, keep last 32 per source (a reader slower than its input loses
// the oldest frames, which counts as a drop, and never blocks the writer).
eprosima::fastdds::dds::DataWriterQos data_writer_qos();
eprosima::fastdds::dds::DataReaderQos data_reader_qos();
// rc/status: reliable, transient local, keep last 1 per service instance, so a monitor that
// starts late sees every service's latest status at once.
eprosima::fastdds::dds::DataWriterQos status_writer_qos();
eprosima::fastdds::dds::DataReaderQos status_reader_qos();

}  // namespace roadcast::dds

// A reader's limit on the size of a sample, in bytes, which Fast DDS applies before it assembles
// one: a reader whose history is PREALLOCATED_MEMORY_MODE refuses, at its first fragment, a sample
// larger than the payloads it preallocates, and those are as large as the type says it can be.
// fastddsgen sizes an unbounded type as if each sequence held 100 elements, so RoadCast says per
// reader profile how large a sample may be: the property roadcast.max_sample_mb (10^6 bytes) of
// its data_reader profile, under a PREALLOCATED history; DdsParticipant::create_reader sizes the
// reader's payloads by it. A sample over the limit is dropped whole and never reaches RoadCast (it
// is counted, dds/fastdds_log.h); without a limit, one 200 MB sample was assembled in full.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/rtps/attributes/PropertyPolicy.h>
#include <fastdds/rtps/resources/ResourceManagement.h>

namespace roadcast::dds {

inline constexpr const char* kMaxSampleMbProperty = "roadcast.max_sample_mb";
inline constexpr double kMaxSampleMbLimit = 4000;  // the payload size is a 32-bit count of bytes

// The limit in bytes of a reader of that history memory policy and those properties; nullopt
// when they set none (a PREALLOCATED_WITH_REALLOC history grows to any sample). Throws
// runtime::ConfigError naming `what` (a profile or a reader) when the property does not parse as a number of MB in
// (0, kMaxSampleMbLimit], when it is set on a history that is not PREALLOCATED (it would not
// apply), or when a PREALLOCATED history has none (fastddsgen's size would drop legal samples).
std::optional<std::uint32_t> max_sample_bytes(eprosima::fastrtps::rtps::MemoryManagementPolicy_t policy,
                                              const eprosima::fastrtps::rtps::PropertyPolicy& properties, const std::string& what);
inline std::optional<std::uint32_t> max_sample_bytes(const eprosima::fastdds::dds::DataReaderQos& qos, const std::string& what) {
  return max_sample_bytes(qos.endpoint().history_memory_policy, qos.properties(), what);
}

// `qos` with a PREALLOCATED history of payloads of `mb` MB, in place of any limit it had (the
// built-in profiles' way of setting it, and a reader's that takes larger samples than its profile's).
eprosima::fastdds::dds::DataReaderQos limiting_samples_to(eprosima::fastdds::dds::DataReaderQos qos, double mb);

}  // namespace roadcast::dds

#include "dds/reader_sample_limit.h"

#include <cmath>
#include <cstdlib>

#include <fastdds/rtps/attributes/PropertyPolicy.h>
#include <fmt/format.h>

#include "runtime/config_check.h"

namespace roadcast::dds {

using eprosima::fastrtps::rtps::PREALLOCATED_MEMORY_MODE;
using eprosima::fastrtps::rtps::PropertyPolicyHelper;

std::optional<std::uint32_t> max_sample_bytes(eprosima::fastrtps::rtps::MemoryManagementPolicy_t policy,
                                              const eprosima::fastrtps::rtps::PropertyPolicy& properties, const std::string& what) {
  const std::string* text = PropertyPolicyHelper::find_property(properties, kMaxSampleMbProperty);
  const bool preallocated = policy == PREALLOCATED_MEMORY_MODE;
  if (text == nullptr) {
    if (!preallocated) return std::nullopt;
    throw runtime::ConfigError(
        fmt::format("{}: a PREALLOCATED history needs the property {} (MB): without it Fast DDS "
                    "sizes samples as fastddsgen does, and legal samples would be dropped",
                    what, kMaxSampleMbProperty));
  }
  char* end = nullptr;
  const double mb = std::strtod(text->c_str(), &end);
  if (text->empty() || end != text->c_str() + text->size() || !std::isfinite(mb) || mb <= 0 || mb > kMaxSampleMbLimit) {
    throw runtime::ConfigError(
        fmt::format("{}: {} = \"{}\": allowed a number of MB in (0, {}]", what, kMaxSampleMbProperty, *text, kMaxSampleMbLimit));
  }
  if (!preallocated) {
    throw runtime::ConfigError(
        fmt::format("{}: {} applies only to a PREALLOCATED historyMemoryPolicy (a history that "
                    "reallocates grows to any sample)",
                    what, kMaxSampleMbProperty));
  }
  return static_cast<std::uint32_t>(std::llround(mb * 1e6));
}

eprosima::fastdds::dds::DataReaderQos limiting_samples_to(eprosima::fastdds::dds::DataReaderQos qos, double mb) {
  qos.endpoint().history_memory_policy = PREALLOCATED_MEMORY_MODE;
  // Payloads are made as samples come: each is of the limit's size (untouched pages cost nothing).
  qos.resource_limits().allocated_samples = 1;
  if (std::string* limit = PropertyPolicyHelper::find_property(qos.properties(), kMaxSampleMbProperty)) {
    *limit = fmt::format("{}", mb);
  } else {
    qos.properties().properties().emplace_back(kMaxSampleMbProperty, fmt::format("{}", mb));
  }
  return qos;
}

}  // namespace roadcast::dds

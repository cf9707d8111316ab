// Samples as they arrive on the wire: CDR with its encapsulation header, deserialized by the type
// support the readers register (dds::GuardedTypeSupport over fastddsgen's); and back, for the
// seeds and the checks.
#pragma once

#include <cstring>
#include <optional>
#include <string>
#include <string_view>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "dds/guarded_type_support.h"

namespace roadcast::fuzz {

// nullopt when the bytes do not deserialize (the reader would drop them the same way).
// Made once: its constructor computes the type's maximum size, which costs more than a sample.
template <typename PubSubType>
PubSubType& type_support() {
  static PubSubType type;
  return type;
}

template <typename T, typename PubSubType>
std::optional<T> from_cdr(std::string_view bytes) {
  auto& type = type_support<dds::GuardedTypeSupport<PubSubType>>();
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  if (!bytes.empty()) std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  T sample;
  if (!type.deserialize(&payload, &sample)) return std::nullopt;
  return sample;
}

template <typename T, typename PubSubType>
std::string to_cdr(const T& sample) {
  PubSubType& type = type_support<PubSubType>();
  auto size = type.getSerializedSizeProvider(const_cast<T*>(&sample))();
  eprosima::fastrtps::rtps::SerializedPayload_t payload(size);
  if (!type.serialize(const_cast<T*>(&sample), &payload)) return {};
  return std::string(reinterpret_cast<const char*>(payload.data), payload.length);
}

}  // namespace roadcast::fuzz

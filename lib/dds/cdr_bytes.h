// Samples as CDR bytes, with their encapsulation header, as Fast DDS puts them on the wire (and
// as MCAP's cdr encoding stores them); and back, by the type support every reader registers
// (GuardedTypeSupport, which refuses a malformed sample instead of throwing).
#pragma once

#include <cstdint>
#include <cstring>
#include <optional>
#include <string>
#include <string_view>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "dds/guarded_type_support.h"

namespace roadcast::dds {

// Made once per type: its constructor computes the type's maximum size, which costs more than a sample.
template <typename PubSubType>
PubSubType& type_support() {
  static PubSubType type;
  return type;
}

// Serializes samples of one type into one buffer, reused. The buffer is zeroed first: Fast CDR
// skips alignment padding without writing it, so a reused buffer would carry the bytes of the
// sample before into the padding (ROS 2's and Foxglove's writers put zeros there).
template <typename T, typename PubSubType>
class CdrSerializer {
 public:
  // The sample's bytes, valid until the next call; nullptr when it does not serialize.
  const eprosima::fastrtps::rtps::SerializedPayload_t* serialize(const T& sample) {
    T& s = const_cast<T&>(sample);  // fastddsgen's interface takes no const sample
    PubSubType& type = type_support<PubSubType>();
    const std::uint32_t size = type.getSerializedSizeProvider(&s)();
    payload_.reserve(size);
    std::memset(payload_.data, 0, size);
    payload_.length = 0;
    return type.serialize(&s, &payload_) ? &payload_ : nullptr;
  }

 private:
  eprosima::fastrtps::rtps::SerializedPayload_t payload_;
};

// One sample's bytes; empty when it does not serialize.
template <typename T, typename PubSubType>
std::string to_cdr(const T& sample) {
  CdrSerializer<T, PubSubType> serializer;
  const auto* payload = serializer.serialize(sample);
  return payload == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(payload->data), payload->length);
}

// nullopt when the bytes do not deserialize (a reader drops them the same way).
template <typename T, typename PubSubType>
std::optional<T> from_cdr(std::string_view bytes) {
  auto& type = type_support<GuardedTypeSupport<PubSubType>>();
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  if (!bytes.empty()) std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  T sample;
  if (!type.deserialize(&payload, &sample)) return std::nullopt;
  return sample;
}

}  // namespace roadcast::dds

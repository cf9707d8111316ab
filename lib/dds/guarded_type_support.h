// The type support every reader and writer registers: fastddsgen's, with a deserialize that cannot
// throw. fastddsgen's catches only a buffer too short; a malformed encapsulation header (or any
// other fastcdr error) throws out of it, and Fast DDS calls it inside DataReader::take on its
// receive thread, so one malformed sample from any writer ended the process (found by
// fuzz/fuzz_samples.cc; kept in fuzz/regressions). Here such a sample does not deserialize: Fast
// DDS drops it, and it is counted per type for the service to report as malformed_sample.
#pragma once

#include <atomic>
#include <cstdint>
#include <new>

#include <fastcdr/exceptions/Exception.h>
#include <fastdds/rtps/common/SerializedPayload.h>

namespace roadcast::dds {

template <typename Generated>
class GuardedTypeSupport : public Generated {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      if (Generated::deserialize(payload, data)) return true;
    } catch (const eprosima::fastcdr::exception::Exception&) {
    } catch (const std::bad_alloc&) {
    }
    undecodable().fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  // Samples of this type, in this process, that did not deserialize.
  static std::atomic<std::uint64_t>& undecodable() {
    static std::atomic<std::uint64_t> count = 0;
    return count;
  }
};

}  // namespace roadcast::dds

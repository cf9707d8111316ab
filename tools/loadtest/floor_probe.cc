#include "floor_probe.h"

#include <algorithm>
#include <thread>

#include <spdlog/spdlog.h>

#include "core/wall_clock.h"
#include "dds/participant.h"
#include "dds/status_publisher.h"
#include "roadcast_dds/roadcastPubSubTypes.h"
#include "runtime/stop_signal.h"

namespace roadcast::loadtest {

namespace {
constexpr std::uint64_t kProbeHeaderBytes = 24;  // stamp, sequence number, sequence length, encapsulation
}

std::size_t probe_payload_bytes(std::uint64_t serialized_bytes) {
  return static_cast<std::size_t>(serialized_bytes > kProbeHeaderBytes ? serialized_bytes - kProbeHeaderBytes : 0);
}

int publish_probes(const ProbeOptions& o) {
  dds::DdsParticipant participant = o.common.participant();
  dds::Writer<::roadcast_msgs::msg::LoadProbe, ::roadcast_msgs::msg::LoadProbePubSubType> writer(participant, core::kLoadProbeTopic);
  if (!dds::wait_for_matched(writer, o.wait_subscribers, std::chrono::seconds(30))) {
    throw std::runtime_error("probe: no subscriber matched within 30 s");
  }
  const auto period = std::chrono::nanoseconds(static_cast<std::int64_t>(1e9 / std::max(o.rate_hz, 1e-3)));
  auto next = std::chrono::steady_clock::now();
  std::uint64_t sequence = 0;
  ::roadcast_msgs::msg::LoadProbe probe;
  for (const std::uint64_t bytes : o.sizes_bytes) {
    probe.payload().assign(probe_payload_bytes(bytes), 0x5a);
    for (int i = 0; i < o.count && !runtime::stop_requested(); ++i) {
      std::this_thread::sleep_until(next);
      next += period;
      probe.stamp_ns(core::wall_clock_ns());
      probe.sequence_number(sequence++);
      writer.write(probe);
    }
  }
  if (!writer.wait_for_acknowledgments(std::chrono::seconds(5))) spdlog::warn("probe: not every probe was acknowledged");
  return 0;
}

}  // namespace roadcast::loadtest

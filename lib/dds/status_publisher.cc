#include "dds/status_publisher.h"

#include "core/wall_clock.h"

#include <cmath>

namespace roadcast::dds {

StatusPublisher::StatusPublisher(DdsParticipant& participant, ServiceIdentity identity, const runtime::ServiceCounters& counters,
                                 std::chrono::milliseconds period)
    : writer_(participant, core::kStatusTopic),
      identity_(std::move(identity)),
      counters_(counters),
      period_(period),
      certificate_expiring_(participant.certificate_expiring().has_value()) {}

StatusPublisher::StatusPublisher(DdsParticipant& participant, const std::string& service, const std::string& instance,
                                 const std::string& method, const runtime::ServiceCounters& counters, double period_s)
    : StatusPublisher(participant, {service, instance.empty() ? default_instance_name() : instance, method}, counters,
                      std::chrono::milliseconds(std::llround(period_s * 1000))) {}

void StatusPublisher::tick() {
  if (std::chrono::steady_clock::now() - last_ >= period_) publish(::roadcast_msgs::msg::ServiceStatus_Constants::RUNNING);
}

void StatusPublisher::publish(std::uint8_t state) {
  runtime::CounterSnapshot counts = counters_.snapshot();
  if (certificate_expiring_) counts.events.add(core::ServiceEvent::kCertificateExpiring);
  ::roadcast_msgs::msg::ServiceStatus s = to_status_message(identity_, state, counts, core::wall_clock_ns());
  writer_.write(s);
  last_ = std::chrono::steady_clock::now();
}

}  // namespace roadcast::dds

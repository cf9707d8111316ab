// Publishes a service's rc/status once a period, and a last STOPPING sample on the way out.
#pragma once

#include <chrono>

#include "dds/participant.h"
#include "dds/status_conversion.h"
#include "roadcast_dds/roadcastPubSubTypes.h"
#include "runtime/service_counters.h"

namespace roadcast::dds {

class StatusPublisher {
 public:
  // Its writer's QoS is rc/status's from the participant's QoS profiles.
  StatusPublisher(DdsParticipant& participant, ServiceIdentity identity, const runtime::ServiceCounters& counters,
                  std::chrono::milliseconds period);
  // `instance` empty: host:pid. `period_s` as the service configs give it.
  StatusPublisher(DdsParticipant& participant, const std::string& service, const std::string& instance, const std::string& method,
                  const runtime::ServiceCounters& counters, double period_s);
  // Publishes when a period has passed since the last sample.
  void tick();
  void publish(std::uint8_t state);

 private:
  Writer<::roadcast_msgs::msg::ServiceStatus, ::roadcast_msgs::msg::ServiceStatusPubSubType> writer_;
  ServiceIdentity identity_;
  const runtime::ServiceCounters& counters_;
  std::chrono::milliseconds period_;
  bool certificate_expiring_;  // the participant's, at its start
  std::chrono::steady_clock::time_point last_{};
};

}  // namespace roadcast::dds

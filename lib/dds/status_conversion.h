// A service's counters as an rc/status sample.
#pragma once

#include <string>

#include "roadcast_dds/roadcast.h"
#include "runtime/service_counters.h"

namespace roadcast::dds {

struct ServiceIdentity {
  std::string service;   // e.g. roadcast-graph
  std::string instance;  // host:pid unless configured
  std::string method;    // processor or model id
};

// "host:pid" of this process.
std::string default_instance_name();

::roadcast_msgs::msg::ServiceStatus to_status_message(const ServiceIdentity& who, std::uint8_t state,
                                                      const runtime::CounterSnapshot& counters, std::int64_t stamp_ns);

}  // namespace roadcast::dds

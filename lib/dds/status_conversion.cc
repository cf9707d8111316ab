#include "dds/status_conversion.h"

#include <unistd.h>

namespace roadcast::dds {

std::string default_instance_name() {
  char host[256] = {};
  gethostname(host, sizeof(host) - 1);
  return std::string(host) + ":" + std::to_string(getpid());
}

::roadcast_msgs::msg::ServiceStatus to_status_message(const ServiceIdentity& who, std::uint8_t state, const runtime::CounterSnapshot& c,
                                                      std::int64_t stamp_ns) {
  ::roadcast_msgs::msg::ServiceStatus s;
  s.service(who.service);
  s.instance(who.instance);
  s.method(who.method);
  s.stamp_ns(stamp_ns);
  s.state(state);
  s.frames_in(c.frames_in);
  s.frames_out(c.frames_out);
  s.dropped(c.dropped);
  for (int i = 0; i < core::kRejectReasonCount; ++i) {
    const auto reason = static_cast<core::RejectReason>(i);
    if (c.rejected.count(reason) == 0) continue;
    ::roadcast_msgs::msg::RejectionCount r;
    r.reason(std::string(core::reject_reason_name(reason)));
    r.count(static_cast<std::uint64_t>(c.rejected.count(reason)));
    s.rejected().push_back(r);
  }
  for (int i = 0; i < core::kServiceEventCount; ++i) {
    const auto event = static_cast<core::ServiceEvent>(i);
    if (c.events.count(event) == 0) continue;
    ::roadcast_msgs::msg::EventCount e;
    e.event(std::string(core::service_event_name(event)));
    e.count(static_cast<std::uint64_t>(c.events.count(event)));
    s.events().push_back(e);
  }
  s.sources(c.sources);
  s.tracked_agents(c.tracked_agents);
  s.processing_p50_us(c.processing_p50_us);
  s.processing_p99_us(c.processing_p99_us);
  return s;
}

}  // namespace roadcast::dds

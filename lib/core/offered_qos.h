// The QoS a writer offers, as a participant discovers it (dds/writer_discovery.h) and as a
// recording keeps it beside the writer's topic (mcap/offered_qos.h).
#pragma once

#include <limits>

namespace roadcast::core {

struct OfferedQos {
  bool reliable = true;
  bool transient_local = false;
  bool liveliness_manual_by_topic = false;  // false: automatic
  // Durations in seconds; infinity where the writer offers none.
  double deadline_s = std::numeric_limits<double>::infinity();
  double lifespan_s = std::numeric_limits<double>::infinity();
  double liveliness_lease_s = std::numeric_limits<double>::infinity();
};

}  // namespace roadcast::core

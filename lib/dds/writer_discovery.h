// The writers a participant discovers on its domain, with the QoS each offers: what a recorder
// keeps beside a topic's messages (the MCAP ros2 profile's offered_qos_profiles).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include <fastdds/dds/domain/DomainParticipantListener.hpp>

#include "core/offered_qos.h"

namespace roadcast::dds {

struct DiscoveredWriter {
  std::string guid;
  std::string wire_topic;  // as on the wire: rc/agents, rt/roadcast/agents, ...
  std::string type_name;
  core::OfferedQos qos;
  bool removed = false;  // the writer left (or its participant did)
};

// Calls `on_writer` on Fast DDS's discovery thread for each writer discovered, changed or removed,
// guarded (dds/guarded_callback.h): what it throws is counted in failures().
class WriterDiscoveryListener : public eprosima::fastdds::dds::DomainParticipantListener {
 public:
  explicit WriterDiscoveryListener(std::function<void(const DiscoveredWriter&)> on_writer) : on_writer_(std::move(on_writer)) {}
  void on_publisher_discovery(eprosima::fastdds::dds::DomainParticipant*, eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override;
  std::uint64_t failures() const { return failures_.load(); }

 private:
  void report(const eprosima::fastrtps::rtps::WriterDiscoveryInfo& info);

  std::function<void(const DiscoveredWriter&)> on_writer_;
  std::atomic<std::uint64_t> failures_{0};
};

}  // namespace roadcast::dds

#include "mcap/offered_qos.h"

#include <cmath>
#include <cstdint>

#include <fmt/format.h>

namespace roadcast::mcap {
namespace {

// rmw_qos_*_policy_t values of ROS 2 Humble.
constexpr int kHistoryUnknown = 3;
constexpr int kReliabilityReliable = 1, kReliabilityBestEffort = 2;
constexpr int kDurabilityTransientLocal = 1, kDurabilityVolatile = 2;
constexpr int kLivelinessAutomatic = 1, kLivelinessManualByTopic = 3;

// An infinite duration is rmw's {2147483647, 4294967295}, as rosbag2 writes it.
std::string duration_yaml(const char* key, double s) {
  std::int64_t sec = 2147483647;
  std::uint64_t nsec = 4294967295u;
  if (std::isfinite(s) && s >= 0 && s < 2147483647.0) {
    sec = static_cast<std::int64_t>(std::floor(s));
    nsec = static_cast<std::uint64_t>(std::llround((s - static_cast<double>(sec)) * 1e9));
    if (nsec >= 1000000000u) {
      ++sec;
      nsec -= 1000000000u;
    }
  }
  return fmt::format("  {}:\n    sec: {}\n    nsec: {}\n", key, sec, nsec);
}

}  // namespace

std::string offered_qos_profiles_yaml(const std::vector<OfferedQos>& writers) {
  if (writers.empty()) return "[]";
  std::string yaml;
  for (const OfferedQos& q : writers) {
    yaml += fmt::format("- history: {}\n  depth: 0\n  reliability: {}\n  durability: {}\n", kHistoryUnknown,
                        q.reliable ? kReliabilityReliable : kReliabilityBestEffort,
                        q.transient_local ? kDurabilityTransientLocal : kDurabilityVolatile);
    yaml += duration_yaml("deadline", q.deadline_s);
    yaml += duration_yaml("lifespan", q.lifespan_s);
    yaml += fmt::format("  liveliness: {}\n", q.liveliness_manual_by_topic ? kLivelinessManualByTopic : kLivelinessAutomatic);
    yaml += duration_yaml("liveliness_lease_duration", q.liveliness_lease_s);
    yaml += "  avoid_ros_namespace_conventions: false\n";
  }
  return yaml;
}

}  // namespace roadcast::mcap

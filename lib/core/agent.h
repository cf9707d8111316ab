// A road agent as seen at one instant: the unit every stage works on.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace roadcast::core {

using AgentId = std::uint64_t;

// Closed set of classes. A source's class that maps to none of these is rejected, never guessed.
enum class AgentClass : std::uint8_t {
  kCar = 0,
  kTruck = 1,    // trucks, buses and other big vehicles
  kCyclist = 2,  // bicycles and motorcycles with their riders
  kPedestrian = 3,
  kOther = 4,  // a road agent whose source gives no class (Lyft UNKNOWN, Argoverse OTHERS)
};
inline constexpr int kAgentClassCount = 5;

std::string_view agent_class_name(AgentClass c);
// Inverse of agent_class_name ("car", "truck", ...); nullopt for anything else.
std::optional<AgentClass> agent_class_from_name(std::string_view name);

struct Agent {
  AgentId id = 0;
  AgentClass cls = AgentClass::kCar;
  double x_m = 0.0;  // world frame of the source
  double y_m = 0.0;
  double heading_rad = 0.0;
  bool has_heading = false;  // the source recorded it (a dataset's heading column); else derived or unknown
  // Velocity in the world frame when the source measures it; otherwise derived from the track.
  bool has_velocity = false;
  double vx_mps = 0.0;
  double vy_mps = 0.0;
  double length_m = 0.0;
  double width_m = 0.0;
};

}  // namespace roadcast::core

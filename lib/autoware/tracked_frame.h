// Autoware's tracked objects as a RoadCast frame: what every stage reads of one TrackedObjects
// message, and what of the tracker's own it must hand back unchanged in the PredictedObjects made
// from the frame (Autoware's planning follows an object by its UUID).
//
// Each object becomes an agent: its id hashed from its UUID (autoware::agent_id_of: stateless,
// so the same in every process and stable for as long as the tracker keeps the UUID); its class
// from its most probable classification; its position from the pose, its heading from the pose's
// orientation (the yaw of the quaternion), its velocity the twist turned from the object's frame
// into the map's; its length and width from the shape (a box's, a cylinder's diameter, the
// extent of a polygon footprint). The frame's stamp is the header's. A message in another frame
// than the map frame is refused whole: RoadCast runs no TF.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "autoware/tracked_objects.h"
#include "core/expected.h"
#include "core/frame.h"

namespace roadcast::autoware {

// What of an object RoadCast does not compute and the tracker's PredictedObject carries as it came.
struct TrackerIdentity {
  std::array<std::uint8_t, 16> uuid{};
  float existence_probability = 0.0F;
  std::vector<Classification> classification;
  ObjectShape shape;
};

struct TrackedFrame {
  core::Frame frame;
  std::vector<TrackerIdentity> identity;  // one per agent of frame.agents, in its order
};

// The message's frame, or why not (another frame_id than map_frame). The agents are not checked
// here: the frame validator drops a bad one as it does any source's.
core::Expected<TrackedFrame> to_tracked_frame(const TrackedObjects& objects, const std::string& map_frame, std::uint64_t sequence);

// The class of the most probable classification (the first of equals); a label code Autoware does
// not define stays past RoadCast's classes, for the validator to refuse as unknown_class.
core::AgentClass agent_class_of(const std::vector<Classification>& classification);

}  // namespace roadcast::autoware

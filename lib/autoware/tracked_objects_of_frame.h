// A RoadCast frame as Autoware's tracker would publish it: what roadcast-replay --as
// tracked-objects sends, so that a recording drives the whole chain as a vehicle's tracker does
// (tracked objects in, roadcast-autoware-input, the services, PredictedObjects out).
//
// Each agent becomes an object: its UUID from the source and the agent id (autoware::object_uuid,
// so a track keeps its UUID from frame to frame); the class's label with probability 1;
// existence probability 1; the position, the heading as the orientation (available), the
// velocity turned into the object's frame (x along the heading, y to its left); a box of the
// agent's length and width and its class's default height. An agent whose velocity the recording
// did not measure goes out with a zero twist whose variance is (30 m/s)^2 on x and y: unknown.
#pragma once

#include <string>
#include <string_view>

#include "autoware/tracked_objects.h"
#include "core/frame.h"

namespace roadcast::autoware {

TrackedObjects tracked_objects_of(const core::Frame& frame, std::string_view source_id, const std::string& map_frame);

}  // namespace roadcast::autoware

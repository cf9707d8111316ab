// Autoware's tracker's output (autoware_perception_msgs/msg/TrackedObjects) as lib/'s
// autoware::TrackedObjects, field for field, and back; autoware/tracked_frame.h makes a frame of
// it, autoware/tracked_objects_of_frame.h one of a frame.
#pragma once

#include "autoware/tracked_objects.h"
#include "roadcast_dds/autoware_perception.h"

namespace roadcast::steps {

// header.stamp (sec, nanosec) as ns. Every value as it came: what is out of range is the frame
// validator's to refuse.
autoware::TrackedObjects to_tracked_objects(const ::autoware_perception_msgs::msg::TrackedObjects& m);
// Into `m`, reusing its storage; what lib/ does not keep (acceleration, angular velocity, z) is 0.
void to_tracked_objects_message(const autoware::TrackedObjects& objects, ::autoware_perception_msgs::msg::TrackedObjects& m);

}  // namespace roadcast::steps

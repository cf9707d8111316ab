// Autoware's tracker's output (autoware_perception_msgs/msg/TrackedObjects) as lib/'s
// autoware::TrackedObjects, field for field; autoware/tracked_frame.h makes a frame of it.
#pragma once

#include "autoware/tracked_objects.h"
#include "roadcast_dds/autoware_perception.h"

namespace roadcast::steps {

// header.stamp (sec, nanosec) as ns. Every value as it came: what is out of range is the frame
// validator's to refuse.
autoware::TrackedObjects to_tracked_objects(const ::autoware_perception_msgs::msg::TrackedObjects& m);

}  // namespace roadcast::steps

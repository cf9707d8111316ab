// roadcast-autoware's output as the autoware_perception_msgs/msg/PredictedObjects sample.
#pragma once

#include <string>

#include "autoware/predicted_objects.h"
#include "roadcast_dds/autoware_perception.h"

namespace roadcast::steps {

// Into `m`, reusing its storage. header.stamp is the frame's stamp (negative stamps floor to the
// second below, nanosec in [0, 1e9)); each path's time_step likewise.
void to_predicted_objects_message(const autoware::PredictedObjects& objects, const std::string& frame_id,
                                  ::autoware_perception_msgs::msg::PredictedObjects& m);

}  // namespace roadcast::steps

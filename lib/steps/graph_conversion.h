// The graph stage's output as an rc/graph sample.
#pragma once

#include <string>

#include "core/frame.h"
#include "graph/accumulated_degree.h"
#include "graph/graph_processor.h"
#include "roadcast_dds/roadcast.h"

namespace roadcast::steps {

::roadcast_msgs::msg::TrafficGraph to_graph_message(const std::string& source_id, const core::Frame& frame, const graph::GraphFrame& graph,
                                                    const graph::AccumulatedDegreeTracker& degrees);

}  // namespace roadcast::steps

// rc/agents samples to and from core frames.
#pragma once

#include <string>

#include "core/frame.h"
#include "roadcast_dds/roadcast.h"

namespace roadcast::steps {

// A class code outside the enum is kept as is, for core::FrameValidator to refuse and count.
core::Frame to_core_frame(const ::roadcast_msgs::msg::AgentFrame& sample);
::roadcast_msgs::msg::AgentFrame to_agent_frame(const std::string& source_id, const core::Frame& frame);

}  // namespace roadcast::steps

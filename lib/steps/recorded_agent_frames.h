// The rc/agents frames of an MCAP recording (roadcast-record's, or any whose channel is rc/agents
// or ROS 2's /roadcast/agents with CDR messages), as scenes for roadcast-replay: one per source id,
// named by it, its frames in recorded order with their recorded stamps and sequences.
#pragma once

#include <string>
#include <vector>

#include "core/read_report.h"
#include "core/scene.h"

namespace roadcast::steps {

// Throws mcap::McapError when the file is not a whole MCAP file (cut short, say) or no channel of
// it carries rc/agents; a message that does not decode is counted in `report` as an error naming
// the file and the message, and skipped.
std::vector<core::Scene> read_recorded_agent_frames(const std::string& path, core::ReadReport& report);

}  // namespace roadcast::steps

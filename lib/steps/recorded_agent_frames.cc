#include "steps/recorded_agent_frames.h"

#include <algorithm>
#include <map>

#include <fmt/format.h>

#include "core/topic_names.h"
#include "dds/cdr_bytes.h"
#include "mcap/mcap_reader.h"
#include "roadcast_dds/roadcastPubSubTypes.h"
#include "steps/agent_frame_conversion.h"

namespace roadcast::steps {
namespace {

bool carries_agents(const mcap::Channel& c) {
  return c.message_encoding == "cdr" && (c.topic == core::kAgentsTopic || c.topic == core::ros2_topic_name(core::kAgentsTopic) ||
                                         c.topic == core::wire_topic_name(core::kAgentsTopic, core::TopicNaming::kRos2));
}

// The median step between a scene's stamps: its grid for frame indexes and loops.
std::int64_t median_step_ns(const std::vector<core::Frame>& frames) {
  std::vector<std::int64_t> steps;
  for (std::size_t i = 1; i < frames.size(); ++i) steps.push_back(frames[i].stamp_ns - frames[i - 1].stamp_ns);
  if (steps.empty()) return 0;
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
  return std::max<std::int64_t>(steps[steps.size() / 2], 0);
}

}  // namespace

std::vector<core::Scene> read_recorded_agent_frames(const std::string& path, core::ReadReport& report) {
  mcap::McapReader reader(path);
  std::map<std::string, core::Scene> scenes;
  mcap::McapMessage message;
  bool any_channel = false;
  std::int64_t index = 0;
  while (reader.next(message)) {
    ++index;
    if (!carries_agents(reader.channels().at(message.channel_id))) continue;
    any_channel = true;
    ++report.lines;
    const auto sample = dds::from_cdr<::roadcast_msgs::msg::AgentFrame, ::roadcast_msgs::msg::AgentFramePubSubType>(
        std::string_view(reinterpret_cast<const char*>(message.data.data()), message.data.size()));
    if (!sample) {
      report.error(path, index, fmt::format("message {} of the agents channel does not decode as an AgentFrame", message.sequence));
      continue;
    }
    core::Scene& scene = scenes[sample->source_id()];
    scene.name = sample->source_id();
    scene.frames.push_back(to_core_frame(*sample));
  }
  if (!any_channel) throw mcap::McapError(path + ": no rc/agents (or /roadcast/agents) messages in it");
  std::vector<core::Scene> out;
  for (auto& [id, scene] : scenes) {
    scene.step_ns = median_step_ns(scene.frames);
    for (std::size_t i = 0; i < scene.frames.size(); ++i) scene.frames[i].index = static_cast<std::int64_t>(i);
    out.push_back(std::move(scene));
  }
  return out;
}

}  // namespace roadcast::steps

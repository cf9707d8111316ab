#include "security/topic_grants.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "core/topic_names.h"

namespace roadcast::security {

const std::vector<TopicGrant>& program_grants() {
  using namespace core;  // the topic names
  static const std::vector<TopicGrant> grants = {
      {"roadcast-graph", {kGraphTopic, kStatusTopic}, {kAgentsTopic}},
      {"roadcast-trajectory", {kTrajectoryForecastTopic, kStatusTopic}, {kAgentsTopic}},
      {"roadcast-spectral", {kSpectrumForecastTopic, kStatusTopic}, {kGraphTopic}},
      // The learned classifier reads the agents, the theta' rule stream 2's forecast.
      {"roadcast-behavior", {kBehaviorTopic, kStatusTopic}, {kAgentsTopic, kSpectrumForecastTopic}},
      // Autoware's topics are the adapter's default output and the tracker's default topic; a
      // deployment that renames them grants its own.
      {"roadcast-autoware", {kAutowareObjectsTopic, kStatusTopic}, {kAgentsTopic, kTrajectoryForecastTopic, kAutowareTrackedObjectsTopic}},
      // The input side: the tracker's objects in, RoadCast's frames out.
      {"roadcast-autoware-input", {kAgentsTopic, kStatusTopic}, {kAutowareTrackedObjectsTopic}},
      // It plays a recording as frames or as Autoware's tracker (--as tracked-objects).
      {"roadcast-replay", {kAgentsTopic, kAutowareTrackedObjectsTopic}, {}},
      // The live view only reads: each frame's parts and every stage's status.
      {"roadcast-view", {}, {kAgentsTopic, kGraphTopic, kTrajectoryForecastTopic, kBehaviorTopic, kStatusTopic}},
      {"roadcast-echo", {}, {kAgentsTopic, kGraphTopic, kSpectrumForecastTopic, kTrajectoryForecastTopic, kBehaviorTopic, kStatusTopic}},
      // Its floor probe is a child process of the same identity, publisher and reader of the probe topic.
      {"roadcast-loadtest",
       {kLoadProbeTopic},
       {kAgentsTopic, kGraphTopic, kSpectrumForecastTopic, kTrajectoryForecastTopic, kBehaviorTopic, kStatusTopic, kLoadProbeTopic}},
  };
  return grants;
}

std::optional<TopicGrant> program_grant(const std::string& identity) {
  for (const TopicGrant& g : program_grants()) {
    if (g.identity == identity) return g;
  }
  return std::nullopt;
}

void check_grant(const TopicGrant& grant) {
  const std::string& id = grant.identity;
  const bool name_ok = !id.empty() && id.size() <= 64 && id.front() != '.' && std::all_of(id.begin(), id.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '-' || c == '_' || c == '.';
  });
  if (!name_ok) {
    throw std::invalid_argument("identity \"" + id + "\": 1 to 64 letters, digits, '-', '_' or '.', not starting with '.'");
  }
  for (const auto* topics : {&grant.publish, &grant.subscribe}) {
    for (const std::string& t : *topics) {
      // A grant names a native topic (it holds under either naming), or a ROS 2 topic's DDS name
      // (rt/...), as roadcast-autoware's output is.
      const std::string_view prefix = t.rfind(core::kNativeTopicPrefix, 0) == 0 ? core::kNativeTopicPrefix : std::string_view("rt/");
      const bool topic_ok = t.size() > prefix.size() && t.rfind(prefix, 0) == 0 && t.back() != '/' &&
                            std::all_of(t.begin() + static_cast<std::ptrdiff_t>(prefix.size()), t.end(),
                                        [](unsigned char c) { return std::isalnum(c) || c == '_' || c == '/'; });
      if (!topic_ok) {
        throw std::invalid_argument("identity \"" + id + "\": topic \"" + t +
                                    "\" is not a RoadCast topic (rc/...) or a ROS 2 one (rt/...)");
      }
    }
  }
}

}  // namespace roadcast::security

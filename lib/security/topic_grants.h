// What each identity of a RoadCast keystore may do on the DDS domain: the topics it may publish
// and those it may subscribe; the permissions document denies everything else. RoadCast's own
// programs get exactly the topics they use (least privilege); a consumer is granted what it is
// given when it is added (roadcast-keystore add-identity planner --subscribe rc/behavior).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace roadcast::security {

struct TopicGrant {
  std::string identity;  // the keystore's name for it: "roadcast-graph", "planner"
  std::vector<std::string> publish;
  std::vector<std::string> subscribe;
};

// The four services, the Autoware adapter, the replay, the echo tool and the load test.
const std::vector<TopicGrant>& program_grants();
std::optional<TopicGrant> program_grant(const std::string& identity);

// Throws std::invalid_argument for an identity name that cannot name a keystore folder and a
// certificate's common name (letters, digits, '-', '_' and '.', 1 to 64 characters, not starting
// with '.'), or a topic outside RoadCast's names (rc/ followed by letters, digits, '_' and '/')
// and ROS 2's (rt/ likewise).
void check_grant(const TopicGrant& grant);

}  // namespace roadcast::security

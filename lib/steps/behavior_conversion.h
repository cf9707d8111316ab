// The behavior labels as rc/behavior samples.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "behavior/behavior_label.h"
#include "roadcast_dds/roadcast.h"

namespace roadcast::steps {

// horizon_s: how far ahead the labels look (the rule: the forecast's horizon; the learned
// classifier labels the driver from the observed window: 0).
::roadcast_msgs::msg::BehaviorForecast to_behavior_message(const std::string& source_id, std::int64_t stamp_ns, std::uint64_t sequence,
                                                           const std::string& method, double horizon_s,
                                                           const std::vector<behavior::AgentLabel>& labels);
::roadcast_msgs::msg::BehaviorForecast to_behavior_message(const ::roadcast_msgs::msg::SpectrumForecast& from, const std::string& method,
                                                           const std::vector<behavior::AgentLabel>& labels);

}  // namespace roadcast::steps

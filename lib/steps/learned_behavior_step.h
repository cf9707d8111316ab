// roadcast-behavior's step for the learned classifier: an rc/agents sample converted, admitted and
// classified (behavior::LearnedBehaviorStage), the labels as an rc/behavior sample.
// process() and housekeeping() are as dds::serve_step runs them (dds/service_loop.h).
#pragma once

#include <string>

#include "behavior/learned_behavior_stage.h"
#include "core/receiver_clock.h"
#include "roadcast_dds/roadcast.h"
#include "runtime/service_counters.h"
#include "runtime/stage_logs.h"

namespace roadcast::steps {

class LearnedBehaviorStep {
 public:
  LearnedBehaviorStep(const config::BehaviorServiceConfig& config, behavior::BehaviorClassifierModel model, std::string method,
                      runtime::ServiceCounters& counters, core::ReceiverClock clock = core::steady_now_ns);
  bool process(const ::roadcast_msgs::msg::AgentFrame& sample, ::roadcast_msgs::msg::BehaviorForecast& out);
  void housekeeping();
  const behavior::LearnedBehaviorStage& stage() const { return stage_; }

 private:
  runtime::StageLogs logs_;
  behavior::LearnedBehaviorStage stage_;
};

}  // namespace roadcast::steps

// roadcast-behavior's step for the learned classifier: an rc/agents sample converted, admitted and
// classified (inference::LearnedBehaviorStage), the labels as an rc/behavior sample.
// process() and housekeeping() are as dds::serve_step runs them (dds/service_loop.h).
#pragma once

#include <string>

#include "core/receiver_clock.h"
#include "inference/learned_behavior_stage.h"
#include "roadcast_dds/roadcast.h"
#include "runtime/service_counters.h"
#include "runtime/stage_logs.h"

namespace roadcast::steps {

class LearnedBehaviorStep {
 public:
  LearnedBehaviorStep(const config::BehaviorServiceConfig& config, inference::BehaviorClassifierModel model, std::string method,
                      runtime::ServiceCounters& counters, core::ReceiverClock clock = core::steady_now_ns);
  bool process(const ::roadcast_msgs::msg::AgentFrame& sample, ::roadcast_msgs::msg::BehaviorForecast& out);
  void housekeeping();
  const inference::LearnedBehaviorStage& stage() const { return stage_; }

 private:
  runtime::StageLogs logs_;
  inference::LearnedBehaviorStage stage_;
};

}  // namespace roadcast::steps

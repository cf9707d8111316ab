// roadcast-behavior's step for the paper's rule: an rc/spectrum_forecast sample's theta' labelled
// (behavior::ThetaRuleStage), the labels as an rc/behavior sample.
// process() and housekeeping() are as dds::serve_step runs them (dds/service_loop.h).
#pragma once

#include "behavior/theta_rule_stage.h"
#include "core/receiver_clock.h"
#include "roadcast_dds/roadcast.h"
#include "runtime/service_counters.h"
#include "runtime/stage_logs.h"

namespace roadcast::steps {

class ThetaRuleStep {
 public:
  ThetaRuleStep(const config::BehaviorServiceConfig& config, runtime::ServiceCounters& counters,
                core::ReceiverClock clock = core::steady_now_ns);
  bool process(const ::roadcast_msgs::msg::SpectrumForecast& sample, ::roadcast_msgs::msg::BehaviorForecast& out);
  void housekeeping();
  const behavior::ThetaRuleStage& stage() const { return stage_; }

 private:
  runtime::StageLogs logs_;
  behavior::ThetaRuleStage stage_;
};

}  // namespace roadcast::steps

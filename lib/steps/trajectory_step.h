// roadcast-trajectory's step: an rc/agents sample converted, admitted into the trajectory stage
// (stream 1 or a baseline), its forecasts as an rc/trajectory_forecast sample.
// process() and housekeeping() are as dds::serve_step runs them (dds/service_loop.h).
#pragma once

#include <memory>
#include <string>

#include "core/receiver_clock.h"
#include "forecast/trajectory_stage.h"
#include "roadcast_dds/roadcast.h"
#include "runtime/service_counters.h"
#include "runtime/stage_logs.h"

namespace roadcast::steps {

class TrajectoryStep {
 public:
  TrajectoryStep(const config::TrajectoryServiceConfig& config, std::unique_ptr<forecast::TrajectoryPredictor> predictor,
                 runtime::ServiceCounters& counters, core::ReceiverClock clock = core::steady_now_ns);
  bool process(const ::roadcast_msgs::msg::AgentFrame& sample, ::roadcast_msgs::msg::TrajectoryForecast& out);
  void housekeeping();
  const forecast::TrajectoryStage& stage() const { return stage_; }
  const std::string& method() const { return method_; }

 private:
  runtime::StageLogs logs_;
  forecast::TrajectoryStage stage_;
  std::string method_;
};

}  // namespace roadcast::steps

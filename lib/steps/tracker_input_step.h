// The step of RoadCast's input from Autoware's tracker: a TrackedObjects sample in, its frame out
// as an rc/agents sample of the configured source (autoware::TrackerInput), every refusal
// counted and logged. process() and housekeeping() are as dds::serve_step runs them
// (dds/service_loop.h).
#pragma once

#include "autoware/tracker_input.h"
#include "autoware_input_config.pb.h"
#include "roadcast_dds/autoware_perception.h"
#include "roadcast_dds/roadcast.h"
#include "runtime/service_counters.h"
#include "runtime/stage_logs.h"

namespace roadcast::steps {

class TrackerInputStep {
 public:
  TrackerInputStep(const config::AutowareInputConfig& config, runtime::ServiceCounters& counters);
  bool process(const ::autoware_perception_msgs::msg::TrackedObjects& sample, ::roadcast_msgs::msg::AgentFrame& out);
  void housekeeping() { logs_.counters.set_state_size(1, 0); }  // one source, no agents kept

 private:
  runtime::StageLogs logs_;
  autoware::TrackerInput input_;
};

}  // namespace roadcast::steps

// roadcast-graph's step: an rc/agents sample converted, admitted into the graph stage, its graph
// and spectrum built as an rc/graph sample, refusals, drops and the stage's events counted.
// process() and housekeeping() are as dds::serve_step runs them (dds/service_loop.h).
#pragma once

#include "core/receiver_clock.h"
#include "graph/graph_stage.h"
#include "graph_service_config.pb.h"
#include "roadcast_dds/roadcast.h"
#include "runtime/service_counters.h"
#include "runtime/stage_logs.h"

namespace roadcast::steps {

class GraphStep {
 public:
  GraphStep(const config::GraphServiceConfig& config, runtime::ServiceCounters& counters, core::ReceiverClock clock = core::steady_now_ns);
  bool process(const ::roadcast_msgs::msg::AgentFrame& sample, ::roadcast_msgs::msg::TrafficGraph& out);
  void housekeeping();

 private:
  runtime::StageLogs logs_;
  graph::GraphStage stage_;
};

}  // namespace roadcast::steps

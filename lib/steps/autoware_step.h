// roadcast-autoware's step: rc/agents and rc/trajectory_forecast samples joined by frame
// (autoware::AdapterStage), Autoware's PredictedObjects out when a sample completes its frame;
// with a tracker configured, its TrackedObjects too, whose identities the frames of its source
// carry out.
// process() and housekeeping() are as dds::serve_step runs them (dds/service_loop.h).
#pragma once

#include <string>

#include "autoware/adapter_stage.h"
#include "autoware/predicted_objects.h"
#include "core/receiver_clock.h"
#include "roadcast_dds/autoware_perception.h"
#include "roadcast_dds/roadcast.h"
#include "runtime/service_counters.h"
#include "runtime/stage_logs.h"

namespace roadcast::steps {

class AutowareStep {
 public:
  AutowareStep(const config::AutowareAdapterConfig& config, runtime::ServiceCounters& counters,
               core::ReceiverClock clock = core::steady_now_ns);
  bool process(const ::roadcast_msgs::msg::AgentFrame& sample, ::autoware_perception_msgs::msg::PredictedObjects& out);
  bool process(const ::roadcast_msgs::msg::TrajectoryForecast& sample, ::autoware_perception_msgs::msg::PredictedObjects& out);
  // Met with the frame of the same stamp of config.tracker.source_id: makes that frame's output
  // when the frame came first and waited for it.
  bool process(const ::autoware_perception_msgs::msg::TrackedObjects& sample, ::autoware_perception_msgs::msg::PredictedObjects& out);
  void housekeeping();

 private:
  bool finish(const std::string& source_id, std::uint64_t sequence, autoware::AdapterStage::Result r,
              ::autoware_perception_msgs::msg::PredictedObjects& out);

  runtime::StageLogs logs_;
  autoware::AdapterStage stage_;
  std::string frame_id_;
  std::string tracker_source_id_;
  std::uint64_t tracked_received_ = 0;  // the tracker's messages carry no sequence number: logged by this
};

}  // namespace roadcast::steps

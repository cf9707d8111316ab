// What each service does with one sample of its input, between its DDS reader and writer: convert
// it, admit it into the stage, process it and build the output message, counting refusals, drops
// and the stage's events. The services and the fuzz targets (fuzz/) run exactly this.
#pragma once

#include <memory>
#include <string>

#include "autoware/adapter_stage.h"
#include "behavior/behavior_stage.h"
#include "behavior/learned_behavior_stage.h"
#include "core/receiver_clock.h"
#include "dds/service_loop.h"
#include "forecast/spectral_stage.h"
#include "forecast/trajectory_stage.h"
#include "graph/graph_stage.h"
#include "roadcast_dds/autoware_perception.h"
#include "roadcast_dds/roadcast.h"
#include "runtime/service_counters.h"

namespace roadcast::dds {

// The logs every step counts into. Not movable: the stage's event sink points at it.
class StepLogs {
 public:
  explicit StepLogs(runtime::ServiceCounters& counters) : counters(counters), refusals(counters), events(counters) {}
  StepLogs(const StepLogs&) = delete;
  StepLogs& operator=(const StepLogs&) = delete;
  // A frame's validation (refusals counted and logged) and the frames missed before it.
  void record(const std::string& source_id, std::uint64_t sequence, const core::ValidationResult& validation, std::uint64_t missed_frames) {
    refusals.record(source_id, sequence, validation);
    if (missed_frames > 0) counters.dropped(missed_frames);
  }

  runtime::ServiceCounters& counters;
  RefusalLog refusals;
  EventLog events;
};

// Each step's process() returns whether `out` holds a message to publish; housekeeping() evicts
// idle sources and counts the state held (the loop runs it between samples).

class GraphStep {
 public:
  GraphStep(const config::GraphServiceConfig& config, runtime::ServiceCounters& counters, core::ReceiverClock clock = core::steady_now_ns);
  bool process(const ::roadcast_msgs::msg::AgentFrame& sample, ::roadcast_msgs::msg::TrafficGraph& out);
  void housekeeping();

 private:
  StepLogs logs_;
  graph::GraphStage stage_;
};

class TrajectoryStep {
 public:
  TrajectoryStep(const config::TrajectoryServiceConfig& config, std::unique_ptr<forecast::TrajectoryPredictor> predictor,
                 runtime::ServiceCounters& counters, core::ReceiverClock clock = core::steady_now_ns);
  bool process(const ::roadcast_msgs::msg::AgentFrame& sample, ::roadcast_msgs::msg::TrajectoryForecast& out);
  void housekeeping();
  const forecast::TrajectoryStage& stage() const { return stage_; }
  const std::string& method() const { return method_; }

 private:
  StepLogs logs_;
  forecast::TrajectoryStage stage_;
  std::string method_;
};

class SpectralStep {
 public:
  SpectralStep(const config::SpectralServiceConfig& config, std::unique_ptr<forecast::SpectrumPredictor> predictor,
               runtime::ServiceCounters& counters, core::ReceiverClock clock = core::steady_now_ns);
  bool process(const ::roadcast_msgs::msg::TrafficGraph& sample, ::roadcast_msgs::msg::SpectrumForecast& out);
  void housekeeping();
  const std::string& method() const { return method_; }

 private:
  StepLogs logs_;
  config::BehaviorConfig::ThetaVariant variant_;
  forecast::SpectralStage stage_;
  std::string method_;
};

class BehaviorStep {
 public:
  BehaviorStep(const config::BehaviorServiceConfig& config, runtime::ServiceCounters& counters,
               core::ReceiverClock clock = core::steady_now_ns);
  bool process(const ::roadcast_msgs::msg::SpectrumForecast& sample, ::roadcast_msgs::msg::BehaviorForecast& out);
  void housekeeping();
  const behavior::BehaviorStage& stage() const { return stage_; }

 private:
  StepLogs logs_;
  behavior::BehaviorStage stage_;
};

// The learned classifier's step: rc/agents in, rc/behavior out.
class LearnedBehaviorStep {
 public:
  LearnedBehaviorStep(const config::BehaviorServiceConfig& config, behavior::BehaviorClassifierModel model, std::string method,
                      runtime::ServiceCounters& counters, core::ReceiverClock clock = core::steady_now_ns);
  bool process(const ::roadcast_msgs::msg::AgentFrame& sample, ::roadcast_msgs::msg::BehaviorForecast& out);
  void housekeeping();
  const behavior::LearnedBehaviorStage& stage() const { return stage_; }

 private:
  StepLogs logs_;
  behavior::LearnedBehaviorStage stage_;
};

// roadcast-autoware's step: rc/agents and rc/trajectory_forecast in, Autoware's PredictedObjects
// out when a sample completes its frame.
class AutowareStep {
 public:
  AutowareStep(const config::AutowareAdapterConfig& config, runtime::ServiceCounters& counters,
               core::ReceiverClock clock = core::steady_now_ns);
  bool process(const ::roadcast_msgs::msg::AgentFrame& sample, ::autoware_perception_msgs::msg::PredictedObjects& out);
  bool process(const ::roadcast_msgs::msg::TrajectoryForecast& sample, ::autoware_perception_msgs::msg::PredictedObjects& out);
  void housekeeping();

 private:
  bool finish(const std::string& source_id, std::uint64_t sequence, const autoware::AdapterStage::Result& r,
              ::autoware_perception_msgs::msg::PredictedObjects& out);

  StepLogs logs_;
  autoware::AdapterStage stage_;
  std::string frame_id_;
  autoware::PredictedObjects objects_;  // kept: its storage is reused frame after frame
};

}  // namespace roadcast::dds

// The services' sample steps (steps/graph_step.h and the others), by default with their default configs and
// shipped models, chained as the topics chain them (roadcast-behavior both ways: the learned
// classifier on rc/agents, the rule on rc/spectrum_forecast; roadcast-autoware on rc/agents and
// the trajectory forecasts and the tracker's messages; roadcast-autoware-input before them all; roadcast-view on the input samples and the
// graphs: what it draws of the services' own forecasts is what check_finite checks, and drawing them under ASan would cost the target two
// thirds of its runs), on a clock the input drives. Every message a step publishes must serialize and read back, every forecast must be
// finite with positive sigmas, and every scene the view shows must be JSON without a null.
#pragma once

#include <cstdint>
#include <memory>

#include "core/scene.h"
#include "inference/behavior_model_loading.h"
#include "roadcast_dds/roadcast.h"
#include "runtime/service_counters.h"
#include "steps/autoware_step.h"
#include "steps/graph_step.h"
#include "steps/learned_behavior_step.h"
#include "steps/spectral_step.h"
#include "steps/theta_rule_step.h"
#include "steps/tracker_input_step.h"
#include "steps/trajectory_step.h"
#include "steps/view_step.h"

namespace roadcast::fuzz {

struct PipelineConfigs {
  config::GraphServiceConfig graph;
  config::TrajectoryServiceConfig trajectory;
  config::SpectralServiceConfig spectral;
  config::BehaviorServiceConfig behavior;
  config::AutowareAdapterConfig autoware;  // reading the tracker (tracker {}): its messages reach it too
  config::AutowareInputConfig tracker_input;
  PipelineConfigs() { autoware.mutable_tracker(); }
};

// 2.5 s of 20 synthetic agents at 10 Hz: the models' histories (2 s) fill, and they forecast.
const core::Scene& small_synthetic_scene();

class Pipeline {
 public:
  // The predictors made by the services' factories from `configs` (models read and checked).
  explicit Pipeline(const PipelineConfigs& configs);
  // Default configs, and predictors shared by every pipeline of this process: the shipped models
  // read once (a predictor keeps no state between calls; the stages keep it all).
  static std::unique_ptr<Pipeline> with_shared_models();
  // One sample into roadcast-graph, roadcast-trajectory, the learned roadcast-behavior and
  // roadcast-view; the graph published goes on.
  void agents(const ::roadcast_msgs::msg::AgentFrame& sample);
  // One sample into roadcast-spectral and roadcast-view; the forecast published goes on.
  void graph(const ::roadcast_msgs::msg::TrafficGraph& sample);
  // One sample into the rule's roadcast-behavior.
  void spectrum(const ::roadcast_msgs::msg::SpectrumForecast& sample);
  // One sample into roadcast-autoware and roadcast-view, after a frame of its key (source, stamp, sequence) holding
  // an agent for each id it forecasts, so that a whole sample completes its frame.
  void trajectory_forecast(const ::roadcast_msgs::msg::TrajectoryForecast& sample);
  // One message of Autoware's tracker into roadcast-autoware (its identities kept) and
  // roadcast-autoware-input; the frame published goes on into agents().
  void tracked(const ::autoware_perception_msgs::msg::TrackedObjects& sample);
  // The receiver's clock moves on, and every step does its housekeeping.
  void advance(std::int64_t ns);
  // Every frame of `scene` into agents(), a step apart.
  void replay(const core::Scene& scene);

 private:
  // An rc/agents or rc/trajectory_forecast sample into roadcast-autoware.
  template <typename Sample>
  void to_autoware(const Sample& sample);
  template <typename Sample>
  void to_view(const Sample& sample);

  Pipeline(const PipelineConfigs& configs, std::unique_ptr<forecast::TrajectoryPredictor> trajectory,
           std::unique_ptr<forecast::SpectrumPredictor> spectral, inference::LoadedBehaviorModel behavior);

  std::int64_t now_ns_ = 1'000'000'000;
  std::uint32_t published_modes_;  // the trajectory config's: 0 publishes every mode
  runtime::ServiceCounters counters_;
  steps::GraphStep graph_;
  steps::TrajectoryStep trajectory_;
  steps::SpectralStep spectral_;
  steps::ThetaRuleStep behavior_;
  steps::LearnedBehaviorStep learned_behavior_;
  steps::AutowareStep autoware_;
  steps::TrackerInputStep tracker_input_;
  steps::ViewStep view_;
};

}  // namespace roadcast::fuzz

// The learned behavior classifier as roadcast-behavior runs it on rc/agents: frames of any number
// of sources admitted (core::SourceAdmission: order, state, content), each source's agent tracks
// kept (forecast::AgentHistory, sized to the model's observed window), and every agent of the
// frame labelled: the most likely class of the model on its features, UNKNOWN while its track is
// shorter than the window. A frame whose labelling throws is refused (internal_error) and its
// source reset; the stage goes on.
#pragma once

#include <string>
#include <vector>

#include "behavior/behavior_label.h"
#include "core/source_admission.h"
#include "core/stage_result.h"
#include "forecast/agent_history.h"
#include "forecast_service_config.pb.h"
#include "inference/behavior_classifier_model.h"

namespace roadcast::inference {

class LearnedBehaviorStage {
 public:
  // method: the id named on every message (the model's).
  LearnedBehaviorStage(const config::BehaviorServiceConfig& config, BehaviorClassifierModel model, std::string method,
                       core::ServiceEventSink events = {}, core::ReceiverClock clock = core::steady_now_ns);

  // The output: the frame's labels, in its agent order (after validation).
  using Result = core::StageResult<std::vector<behavior::AgentLabel>>;
  Result process(const std::string& source_id, core::Frame& frame);
  void evict_idle() { sources_.table().evict_idle(); }
  std::size_t sources() const { return sources_.table().size(); }
  std::size_t tracked_agents() const { return sources_.tracked_agents(); }
  const std::string& method() const { return method_; }

 private:
  std::vector<behavior::AgentLabel> label(const core::Frame& frame, const forecast::AgentHistory& history) const;

  BehaviorClassifierModel model_;
  std::string method_;
  std::int64_t step_ns_;
  core::SourceAdmission<forecast::AgentHistory> sources_;
  core::ServiceEventSink events_;
};

}  // namespace roadcast::inference

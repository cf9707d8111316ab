// The trajectory stage as roadcast-trajectory runs it: frames of any number of sources admitted
// (core::SourceAdmission: order, state, content), each source's agent tracks kept, and every agent
// with enough observed samples forecast by the configured predictor, with the tracks of the agents
// around it when the predictor reads neighbours. With sharding, only this worker's agents are
// forecast, and only their tracks kept unless the predictor reads neighbours (then every agent's,
// so that each of this worker's sees all of its neighbours); every agent of the frame is
// validated, so all workers refuse the same frames. A frame whose forecast throws is refused (internal_error) and its
// source reset; the stage goes on.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/agent_shard.h"
#include "core/source_admission.h"
#include "core/stage_result.h"
#include "forecast/agent_history.h"
#include "forecast/trajectory_predictor.h"
#include "forecast_service_config.pb.h"

namespace roadcast::forecast {

struct AgentForecast {
  core::AgentId id = 0;
  std::vector<TrajectoryMode> modes;  // most likely first
  std::string method;                 // the model, or the baseline that stood in for it
};

// The output: the frame's forecasts, in its agent order.
using TrajectoryStageResult = core::StageResult<std::vector<AgentForecast>>;

class TrajectoryStage {
 public:
  TrajectoryStage(const config::TrajectoryServiceConfig& config, std::unique_ptr<TrajectoryPredictor> predictor,
                  core::ServiceEventSink events = {}, core::ReceiverClock clock = core::steady_now_ns);

  TrajectoryStageResult process(const std::string& source_id, core::Frame& frame);
  // Evicts sources idle on the receiver's clock; the service calls it between samples too.
  void evict_idle() { sources_.table().evict_idle(); }
  std::size_t sources() const { return sources_.table().size(); }
  std::size_t tracked_agents() const { return sources_.tracked_agents(); }
  const TrajectoryPredictor& predictor() const { return *predictor_; }
  std::int64_t step_ns() const { return request_.step_ns; }
  const core::AgentShard& shard() const { return shard_; }

 private:
  core::SourceAdmission<AgentHistory> sources_;
  core::ServiceEventSink events_;
  std::unique_ptr<TrajectoryPredictor> predictor_;
  TrajectoryRequest request_;
  core::AgentShard shard_;
};

}  // namespace roadcast::forecast

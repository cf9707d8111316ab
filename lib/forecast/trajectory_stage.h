// The trajectory stage as roadcast-trajectory runs it: frames of any number of sources admitted
// (core::SourceAdmission), each source's agent tracks kept, and every agent with enough observed
// samples forecast by the configured predictor. With sharding, only this worker's agents are kept
// and forecast; every agent of the frame is validated, so all workers refuse the same frames.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "core/agent_shard.h"
#include "core/source_admission.h"
#include "forecast/agent_history.h"
#include "forecast/trajectory_predictor.h"
#include "forecast_service_config.pb.h"

namespace roadcast::forecast {

struct AgentForecast {
  core::AgentId id = 0;
  std::vector<GaussianStep> steps;
};

struct TrajectoryStageResult {
  core::ValidationResult validation;
  bool accepted = false;
  std::uint64_t missed_frames = 0;
  std::vector<AgentForecast> forecasts;  // in the frame's agent order
};

class TrajectoryStage {
 public:
  TrajectoryStage(const config::TrajectoryServiceConfig& config, std::unique_ptr<TrajectoryPredictor> predictor);

  TrajectoryStageResult process(const std::string& source_id, core::Frame& frame);
  const TrajectoryPredictor& predictor() const { return *predictor_; }
  std::int64_t step_ns() const { return request_.step_ns; }
  const core::AgentShard& shard() const { return shard_; }

 private:
  core::SourceAdmission<AgentHistory> sources_;
  std::unique_ptr<TrajectoryPredictor> predictor_;
  TrajectoryRequest request_;
  core::AgentShard shard_;
};

}  // namespace roadcast::forecast

// The constant-velocity baseline: the agent keeps the velocity it had over its last
// `velocity_steps` observed steps (1 = from the last two positions). The uncertainty grows
// linearly with lead time, isotropic: sigma(t) = sigma0 + growth * t. A real method, named as the
// baseline every learned model is measured against.
#pragma once

#include "forecast/trajectory_predictor.h"

namespace roadcast::forecast {

struct ConstantVelocityParameters {
  int velocity_steps = 1;
  double sigma0_m = 0.3;
  double sigma_growth_mps = 0.5;
};

class ConstantVelocityPredictor : public TrajectoryPredictor {
 public:
  explicit ConstantVelocityPredictor(ConstantVelocityParameters p);
  std::string method() const override;
  std::vector<std::optional<TrajectoryPrediction>> predict(const std::vector<const Track*>& tracks, const TrajectoryRequest& request,
                                                           const NeighbourTracks& neighbours) override;
  std::optional<GaussianSteps> predict_one(const Track& track, const TrajectoryRequest& request) const;

 private:
  ConstantVelocityParameters p_;
};

}  // namespace roadcast::forecast

// A predictor that hands the tracks its primary cannot forecast (too short for a learned model's
// observation window, say) to a fallback, so every agent seen twice still gets a forecast. Its
// method names both.
#pragma once

#include <memory>

#include "forecast/trajectory_predictor.h"

namespace roadcast::inference {

class FallbackPredictor : public forecast::TrajectoryPredictor {
 public:
  FallbackPredictor(std::unique_ptr<forecast::TrajectoryPredictor> primary, std::unique_ptr<forecast::TrajectoryPredictor> fallback);
  std::string method() const override;
  std::vector<std::optional<forecast::TrajectoryPrediction>> predict(const std::vector<const forecast::Track*>& tracks,
                                                                     const forecast::TrajectoryRequest& request,
                                                                     const forecast::NeighbourTracks& neighbours) override;
  forecast::NeighbourReach neighbour_reach() const override { return primary_->neighbour_reach(); }

 private:
  std::unique_ptr<forecast::TrajectoryPredictor> primary_, fallback_;
};

}  // namespace roadcast::inference

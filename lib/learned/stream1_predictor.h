// Stream 1 behind the TrajectoryPredictor interface: each track sampled on the model's step,
// observed in its agent frame, all agents of a call in one batched pass, the modes sorted by
// their probability (the softmax of their logits), and the Gaussians mapped back to the world
// frame (means moved, covariances rotated).
#pragma once

#include <string>

#include "forecast/trajectory_predictor.h"
#include "learned/stream1_inference.h"
#include "learned/stream1_model.h"

namespace roadcast::learned {

class Stream1Predictor : public forecast::TrajectoryPredictor {
 public:
  Stream1Predictor(Stream1Model model, std::string model_id);
  Stream1Predictor(const Stream1Predictor&) = delete;
  Stream1Predictor& operator=(const Stream1Predictor&) = delete;
  std::string method() const override { return model_id_; }
  // Forecasts min(request.steps, the model's horizon) steps of the request.modes most likely modes
  // (all with 0); request.step_ns must be the model's
  // step (the factory checks the service config against the model at start).
  // A track forecast must reach back observed_steps - 1 model steps (forecast::positions_on_step).
  std::vector<std::optional<forecast::TrajectoryPrediction>> predict(
      const std::vector<const std::deque<forecast::TrackSample>*>& tracks, const forecast::TrajectoryRequest& request) override;

 private:
  Stream1Model model_;
  std::string model_id_;
  Stream1Inference inference_;  // of model_
  // Work buffers of predict, kept between calls: the modes of each agent most likely first, and
  // one step's outputs (agents x outputs) as the network gives them and as Gaussians.
  Eigen::MatrixXi mode_order_;
  Eigen::ArrayXXf outputs_;
  Eigen::ArrayXXd gaussians_;
};

}  // namespace roadcast::learned

// Stream 1 behind the TrajectoryPredictor interface: each track sampled on the model's step,
// observed in its agent frame, the agents of a call in batched passes, the modes sorted by
// their probability (the softmax of their logits), and the Gaussians mapped back to the world
// frame (means moved, covariances rotated). A model that reads lanes reads them from the map it
// is given (inference/stream1_lanes.h), and zeros without one.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "forecast/trajectory_predictor.h"
#include "inference/stream1_inference.h"
#include "inference/stream1_lanes.h"
#include "inference/stream1_model.h"

namespace roadcast::inference {

// The neighbours a model of this geometry reads: none without graph context.
forecast::NeighbourReach stream1_neighbour_reach(const Stream1Geometry& geometry);

class Stream1Predictor : public forecast::TrajectoryPredictor {
 public:
  // Agents per batched pass: a pass's work buffers (the direct head's outputs are 3.6 kB an agent
  // for six modes of 30 steps) then stay in a core's second-level cache, and are finished
  // before the next pass reuses them.
  static constexpr std::size_t kAgentsPerPass = 64;

  Stream1Predictor(Stream1Model model, std::string model_id, std::shared_ptr<const lanes::MapLanes> map = nullptr);
  Stream1Predictor(const Stream1Predictor&) = delete;
  Stream1Predictor& operator=(const Stream1Predictor&) = delete;
  // The model's id; a model on a map's lanes says so.
  std::string method() const override { return lanes_ ? model_id_ + " on the map's lanes" : model_id_; }
  // Forecasts min(request.steps, the model's horizon) steps of the request.modes most likely modes
  // (all with 0); request.step_ns must be the model's
  // step (the factory checks the service config against the model at start).
  // A track forecast must reach back observed_steps - 1 model steps (forecast::positions_on_step).
  std::vector<std::optional<forecast::TrajectoryPrediction>> predict(const std::vector<const forecast::Track*>& tracks,
                                                                     const forecast::TrajectoryRequest& request,
                                                                     const forecast::NeighbourTracks& neighbours) override;
  forecast::NeighbourReach neighbour_reach() const override;

 private:
  Stream1Model model_;
  std::string model_id_;
  Stream1Inference inference_;         // of model_
  std::optional<Stream1Lanes> lanes_;  // a model that reads lanes, on a map
};

}  // namespace roadcast::inference

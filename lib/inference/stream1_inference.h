// Stream 1 as the service runs it: Stream1Model::forward's result, computed in float by
// nn::EncoderDecoderInference (no backward caches, no allocation once the largest batch was seen),
// and handed out per agent as finished Gaussians in the agent frame. The direct head's outputs are
// reordered at construction so that each agent's means, sigmas and rhos of every mode and step lie
// in one contiguous column each: the exp, tanh and scaling run vectorized down them (a recurrent
// decoder's outputs are gathered into that layout).
// A snapshot of the model's weights at construction.
#pragma once

#include <vector>

#include "inference/stream1_model.h"
#include "nn/encoder_decoder_inference.h"

namespace roadcast::inference {

class Stream1Inference {
 public:
  // One agent's Gaussians, one a row: mode m's future step s at row m * predicted_steps + s;
  // columns mean x, mean y (metres, agent frame), sigma x, sigma y (metres), rho.
  using Gaussians = Eigen::Map<Eigen::Array<float, Eigen::Dynamic, 5>>;
  using Block = nn::EncoderDecoderInference<float>::Block;

  explicit Stream1Inference(const Stream1Model& model);
  Stream1Inference(const Stream1Inference&) = delete;
  Stream1Inference& operator=(const Stream1Inference&) = delete;
  void run(const std::vector<const Stream1Observation*>& batch);
  // After run(): batch entry j's Gaussians, as forward() gives them through nn::gaussian_from_raw
  // (sigma = exp of the log sigma within nn::kLogSigmaLimit, rho = tanh of the raw rho within nn::kRhoLimit), and the modes'
  // logits (K x batch). Valid until the next call.
  Gaussians gaussians(Eigen::Index j);
  Block mode_logits() { return network_.summary(); }
  const Stream1Model& model() const { return model_; }

 private:
  // layout: the network's output of each row of Gaussians, the direct head's order or the
  // recurrent decoder's gather.
  Stream1Inference(const Stream1Model& model, std::vector<int> layout);

  const Stream1Model& model_;
  nn::EncoderDecoderInference<float> network_;
  // Recurrent decoder only: the network's output of each row of Gaussians (direct: the head is
  // reordered instead), and the outputs gathered in that order.
  std::vector<int> order_;
  Eigen::MatrixXf recurrent_outputs_;
  // Per row of Gaussians: the time of its step (for the constant-velocity reference; 0 without
  // the residual option) and what its log sigmas gain (Stream1Model::log_sigma_offset).
  Eigen::ArrayXf reference_time_s_, log_sigma_offset_;
  Eigen::Matrix2Xd path_m_;  // a mode's lane path (lane_reference_m), kept from call to call
};

}  // namespace roadcast::inference

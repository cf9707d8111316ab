// Stream 1 as the service runs it: Stream1Model::forward's result, computed in float by
// nn::EncoderDecoderInference (no backward caches, no allocation once the largest batch was seen).
// A snapshot of the model's weights at construction.
#pragma once

#include <vector>

#include "learned/stream1_model.h"
#include "nn/encoder_decoder_inference.h"

namespace roadcast::learned {

class Stream1Inference {
 public:
  using Block = nn::EncoderDecoderInference<float>::Block;

  explicit Stream1Inference(const Stream1Model& model);
  Stream1Inference(const Stream1Inference&) = delete;
  Stream1Inference& operator=(const Stream1Inference&) = delete;
  void run(const std::vector<const Stream1Observation*>& batch);
  // After run(), as Stream1Model::forward gives them: future step s (5 K x batch: per mode mean in
  // metres, agent frame; log sigma; raw rho) and the modes' logits (K x batch). Valid until the
  // next call.
  Block step_outputs(int s) { return network_.step_outputs(s); }
  Block mode_logits() { return network_.summary(); }
  const Stream1Model& model() const { return model_; }

 private:
  const Stream1Model& model_;
  nn::EncoderDecoderInference<float> network_;
};

}  // namespace roadcast::learned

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
  explicit Stream1Inference(const Stream1Model& model);
  Stream1Inference(const Stream1Inference&) = delete;
  Stream1Inference& operator=(const Stream1Inference&) = delete;
  // Column s * batch.size() + j: future step s of observation j, as Stream1Model::forward gives
  // it (mean in metres, agent frame; log sigma; raw rho). Valid until the next call.
  Eigen::Ref<Eigen::MatrixXf> run(const std::vector<const Stream1Observation*>& batch);
  const Stream1Model& model() const { return model_; }

 private:
  const Stream1Model& model_;
  nn::EncoderDecoderInference<float> network_;
};

}  // namespace roadcast::learned

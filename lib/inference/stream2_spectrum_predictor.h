// Stream 2 behind the SpectrumPredictor interface: the source's observations read on the model's
// step at any rate (forecast::step_sources: the nearest within a quarter step, else linear
// between the two around); every agent of the newest observation present in every observation
// its steps read gets its spectral coordinates forecast, in batched passes; the others,
// and any observation of another k, keep persistence. Each agent's forecast names its method.
// theta' is held: the rule reads it from the graph stage.
#pragma once

#include <string>

#include "forecast/spectrum_predictor.h"
#include "inference/stream2_model.h"
#include "nn/encoder_decoder_inference.h"

namespace roadcast::inference {

class Stream2SpectrumPredictor : public forecast::SpectrumPredictor {
 public:
  // Agents per pass of the network: its work buffers (the gates of 64 agents are 32 kB at hidden
  // size 32) then stay in a core's first- and second-level caches step after step.
  static constexpr Eigen::Index kAgentsPerPass = 64;

  Stream2SpectrumPredictor(Stream2Model model, std::string model_id);
  std::string method() const override { return model_id_; }
  forecast::SpectrumForecast predict(const std::deque<forecast::SpectrumObservation>& history, int steps, std::int64_t step_ns) override;

 private:
  Stream2Model model_;
  std::string model_id_;
  nn::EncoderDecoderInference<float> network_;  // model_'s network, in float for serving
  forecast::PersistenceSpectrumPredictor persistence_;
};

}  // namespace roadcast::inference

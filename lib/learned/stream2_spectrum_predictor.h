// Stream 2 behind the SpectrumPredictor interface: every agent of the newest observation that was
// seen in each of the model's observed steps (consecutive observations on the model's step) gets
// its spectral coordinates forecast, all in one batched pass; the others, and any observation of
// another k, keep persistence. theta' is held: the rule reads it from the graph stage.
#pragma once

#include <string>

#include "forecast/spectrum_predictor.h"
#include "learned/stream2_model.h"
#include "nn/encoder_decoder_inference.h"

namespace roadcast::learned {

class Stream2SpectrumPredictor : public forecast::SpectrumPredictor {
 public:
  Stream2SpectrumPredictor(Stream2Model model, std::string model_id);
  std::string method() const override { return model_id_; }
  forecast::SpectrumForecast predict(const std::deque<forecast::SpectrumObservation>& history, int steps,
                                     std::int64_t step_ns) override;

 private:
  Stream2Model model_;
  std::string model_id_;
  nn::EncoderDecoderInference<float> network_;  // model_'s network, in float for serving
  forecast::PersistenceSpectrumPredictor persistence_;
};

}  // namespace roadcast::learned

// The spectrum predictor a SpectralServiceConfig names: stream 2's model (default: the one shipped
// in deploy/models) or the persistence baseline. The model is checked against the config at start.
#pragma once

#include <memory>
#include <string>

#include "forecast/spectrum_predictor.h"
#include "forecast_service_config.pb.h"

namespace roadcast::inference {

std::string default_stream2_model_path();

// config_dir: the folder relative model paths are taken from. Throws std::runtime_error when the
// model cannot be loaded or does not fit the config.
std::unique_ptr<forecast::SpectrumPredictor> make_spectrum_predictor(const config::SpectralServiceConfig& config,
                                                                     const std::string& config_dir = ".");

}  // namespace roadcast::inference

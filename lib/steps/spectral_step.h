// roadcast-spectral's step: an rc/graph sample checked and converted, admitted into the spectral
// stage (stream 2 or a baseline), its forecast as an rc/spectrum_forecast sample.
// process() and housekeeping() are as dds::serve_step runs them (dds/service_loop.h).
#pragma once

#include <memory>
#include <string>

#include "behavior_config.pb.h"
#include "core/receiver_clock.h"
#include "forecast/spectral_stage.h"
#include "roadcast_dds/roadcast.h"
#include "runtime/service_counters.h"
#include "runtime/stage_logs.h"

namespace roadcast::steps {

class SpectralStep {
 public:
  SpectralStep(const config::SpectralServiceConfig& config, std::unique_ptr<forecast::SpectrumPredictor> predictor,
               runtime::ServiceCounters& counters, core::ReceiverClock clock = core::steady_now_ns);
  bool process(const ::roadcast_msgs::msg::TrafficGraph& sample, ::roadcast_msgs::msg::SpectrumForecast& out);
  void housekeeping();
  const std::string& method() const { return method_; }

 private:
  runtime::StageLogs logs_;
  config::BehaviorConfig::ThetaVariant variant_;
  forecast::SpectralStage stage_;
  std::string method_;
};

}  // namespace roadcast::steps

// How well the behavior rule recovers the synthetic drivers' true styles (aggressive =
// overspeeding, normal = neutral, conservative = underspeeding): thresholds calibrated on one
// scene, accuracy measured on another.
#pragma once

#include <map>

#include "behavior/behavior_label.h"
#include "behavior_config.pb.h"
#include "data/driver_style.h"
#include "inspect_report.pb.h"
#include "offline/graph_stage_run.h"

namespace roadcast::offline {

behavior::BehaviorLabel label_of_style(data::DriverStyle style);

report::ThresholdAccuracy style_accuracy(const GraphStageRun& calibration,
                                         const std::map<core::AgentId, data::DriverStyle>& calibration_styles,
                                         const GraphStageRun& evaluation,
                                         const std::map<core::AgentId, data::DriverStyle>& evaluation_styles,
                                         config::BehaviorConfig::ThetaVariant variant);

}  // namespace roadcast::offline

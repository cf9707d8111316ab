// roadcast-inspect's work: statistics of a dataset's scenes, their traffic graphs and the behavior
// rule, as a report message (printed as a table or JSON by the tool).
#pragma once

#include <string>
#include <vector>

#include "core/read_report.h"
#include "core/scene.h"
#include "inspect_config.pb.h"
#include "inspect_report.pb.h"

namespace roadcast::inspect {

report::DatasetReport inspect_scenes(const std::string& path, const std::string& format, const std::vector<core::Scene>& scenes,
                                     const core::ReadReport& read, const config::InspectConfig& config);

// The synthetic scene of config.synthetic(), plus the behavior rule's accuracy against the true
// styles for both theta' variants, with thresholds calibrated on a second scene (seed +
// calibration_seed_offset).
report::DatasetReport inspect_synthetic(const config::InspectConfig& config);

}  // namespace roadcast::inspect

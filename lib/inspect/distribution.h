// Summary statistics of a sample for reports.
#pragma once

#include <vector>

#include "inspect_report.pb.h"

namespace roadcast::inspect {

// min, mean, median, 99th percentile (nearest rank) and max; all zero for an empty sample.
report::Distribution summarize(std::vector<double> values);

}  // namespace roadcast::inspect

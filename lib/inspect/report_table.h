// Human-readable rendering of an inspect report.
#pragma once

#include <string>

#include "inspect_report.pb.h"

namespace roadcast::inspect {

std::string format_report_table(const report::InspectReport& report);

}  // namespace roadcast::inspect

// The eval report as Markdown tables: one per split, a row per method, errors in metres.
#pragma once

#include <string>

#include "eval_report.pb.h"

namespace roadcast::eval {

std::string format_eval_markdown(const report::EvalReport& report);

}  // namespace roadcast::eval

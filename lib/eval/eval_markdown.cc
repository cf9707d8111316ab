#include "eval/eval_markdown.h"

#include <cmath>

#include <fmt/format.h>

namespace roadcast::eval {

std::string format_eval_markdown(const report::EvalReport& r) {
  std::string out = fmt::format("## {}\n\nObserve {} steps, predict {} steps of {} s ({} s). Split: {}. Miss: FDE above {} m. {}\n",
                                r.dataset(), r.observed_steps(), r.predicted_steps(), r.step_s(),
                                r.predicted_steps() * r.step_s(), r.split_rule(), r.miss_threshold_m(), r.baseline_choice());
  // RMSE at every whole second of the horizon.
  std::vector<int> columns;
  for (std::uint32_t s = 1; s <= r.predicted_steps(); ++s) {
    const double t = s * r.step_s();
    if (std::abs(t - std::round(t)) < 1e-6 * std::max(1.0, t) || s == r.predicted_steps()) columns.push_back(static_cast<int>(s));
  }
  for (const report::SplitScore& split : r.splits()) {
    out += fmt::format("\n### {} ({} scenes, {} windows)\n\n| method | kind | ADE (m) | FDE (m) |", split.split(), split.scenes(),
                       split.windows());
    for (int s : columns) out += fmt::format(" RMSE {:g} s |", s * r.step_s());
    out += " NLL | in 2σ | miss rate |\n|---|---|---|---|";
    for (std::size_t k = 0; k < columns.size(); ++k) out += "---|";
    out += "---|---|---|\n";
    for (const report::MethodScore& m : split.methods()) {
      out += fmt::format("| {} | {} | {:.3f} | {:.3f} |", m.method(), m.kind(), m.ade_m(), m.fde_m());
      for (int s : columns) out += fmt::format(" {:.3f} |", s <= m.rmse_m_size() ? m.rmse_m(s - 1) : NAN);
      out += fmt::format(" {:.2f} | {:.3f} | {:.3f} |\n", m.nll(), m.coverage_2sigma(), m.miss_rate());
    }
  }
  return out;
}

}  // namespace roadcast::eval

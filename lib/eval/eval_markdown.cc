#include "eval/eval_markdown.h"

#include <cmath>

#include <fmt/format.h>

namespace roadcast::eval {

std::string format_eval_markdown(const report::EvalReport& r) {
  std::string out = fmt::format("## {}\n\nObserve {} steps, predict {} steps of {} s ({} s). Split: {}. Miss: FDE above {} m. {}\n",
                                r.dataset(), r.observed_steps(), r.predicted_steps(), r.step_s(), r.predicted_steps() * r.step_s(),
                                r.split_rule(), r.miss_threshold_m(), r.baseline_choice());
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
    out += " NLL (mixture) | in 2σ | miss rate |\n|---|---|---|---|";
    for (std::size_t k = 0; k < columns.size(); ++k) out += "---|";
    out += "---|---|---|\n";
    for (const report::MethodScore& m : split.methods()) {
      out += fmt::format("| {} | {} | {:.3f} | {:.3f} |", m.method(), m.kind(), m.ade_m(), m.fde_m());
      for (int s : columns) out += fmt::format(" {:.3f} |", s <= m.rmse_m_size() ? m.rmse_m(s - 1) : NAN);
      out += fmt::format(" {:.2f} | {:.3f} | {:.3f} |\n", m.nll(), m.coverage_2sigma(), m.miss_rate());
    }
    if (split.methods_size() == 0) continue;
    // The modes: top-K scores, and the most likely mode's 2-sigma coverage at each whole second.
    out += "\n| method | modes |";
    for (const report::TopKScore& k : split.methods(0).top_k()) {
      out += fmt::format(" minADE_{0} | minFDE_{0} | miss_{0} | MR_{0} (INTERACTION) | Brier-minFDE_{0} |", k.k());
    }
    for (int s : columns) out += fmt::format(" in 2σ {:g} s |", s * r.step_s());
    out += "\n|---|---|";
    for (int k = 0; k < split.methods(0).top_k_size() * 5 + static_cast<int>(columns.size()); ++k) out += "---|";
    out += "\n";
    for (const report::MethodScore& m : split.methods()) {
      out += fmt::format("| {} | {} |", m.method(), m.modes());
      for (const report::TopKScore& k : m.top_k()) {
        out += fmt::format(" {:.3f} | {:.3f} | {:.3f} | {:.3f} | {:.3f} |", k.min_ade_m(), k.min_fde_m(), k.miss_rate(),
                           k.challenge_miss_rate(), k.brier_min_fde_m());
      }
      for (int s : columns)
        out += fmt::format(" {:.3f} |", s <= m.coverage_2sigma_per_step_size() ? m.coverage_2sigma_per_step(s - 1) : NAN);
      out += "\n";
    }
  }
  if (r.has_behavior() && r.behavior().methods_size() > 0) {
    const report::BehaviorReport& b = r.behavior();
    out += fmt::format(
        "\n### behavior (test split; truth: {}; {} windows)\n\n| method | windows | weighted accuracy | "
        "confusion (rows true over / neutral / under; columns predicted, then unknown) | thresholds |\n"
        "|---|---|---|---|---|\n",
        b.truth(), b.windows());
    for (const report::BehaviorScore& m : b.methods()) {
      std::string confusion;
      for (int row = 0; row * 4 < m.confusion_size(); ++row) {
        confusion += row == 0 ? "" : " / ";
        for (int c = 0; c < 4; ++c) confusion += fmt::format("{}{}", c == 0 ? "" : " ", m.confusion(row * 4 + c));
      }
      out += fmt::format("| {} | {} | {:.3f} | {} | {} |\n", m.method(), m.windows(), m.weighted_accuracy(), confusion, m.thresholds());
    }
  }
  return out;
}

}  // namespace roadcast::eval

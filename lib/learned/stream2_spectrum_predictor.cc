#include "learned/stream2_spectrum_predictor.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <unordered_map>

namespace roadcast::learned {

Stream2SpectrumPredictor::Stream2SpectrumPredictor(Stream2Model model, std::string model_id)
    : model_(std::move(model)), model_id_(std::move(model_id)) {}

forecast::SpectrumForecast Stream2SpectrumPredictor::predict(const std::deque<forecast::SpectrumObservation>& history,
                                                             int steps, std::int64_t step_ns) {
  forecast::SpectrumForecast f = persistence_.predict(history, steps, step_ns);
  const int observed = model_.observed_steps();
  const std::int64_t model_step_ns = std::llround(model_.step_s() * 1e9);
  if (static_cast<int>(history.size()) < observed) return f;
  const std::size_t first = history.size() - static_cast<std::size_t>(observed);
  for (std::size_t i = first; i < history.size(); ++i) {
    if (history[i].embedding.cols() != model_.k()) return f;
    if (i > first && 4 * std::llabs(history[i].stamp_ns - history[i - 1].stamp_ns - model_step_ns) > model_step_ns) return f;
  }
  // Row of each agent in each observed step.
  std::vector<std::unordered_map<core::AgentId, Eigen::Index>> rows(static_cast<std::size_t>(observed));
  for (int t = 0; t < observed; ++t) {
    const auto& ids = history[first + static_cast<std::size_t>(t)].ids;
    for (std::size_t r = 0; r < ids.size(); ++r) rows[static_cast<std::size_t>(t)][ids[r]] = static_cast<Eigen::Index>(r);
  }
  const forecast::SpectrumObservation& last = history.back();
  std::vector<Eigen::MatrixXd> inputs;
  std::vector<Eigen::Index> forecast_rows;
  for (std::size_t r = 0; r < last.ids.size(); ++r) {
    Eigen::MatrixXd x(model_.k(), observed);
    bool seen = true;
    for (int t = 0; t < observed && seen; ++t) {
      const auto it = rows[static_cast<std::size_t>(t)].find(last.ids[r]);
      if (it == rows[static_cast<std::size_t>(t)].end()) {
        seen = false;
      } else {
        x.col(t) = history[first + static_cast<std::size_t>(t)].embedding.row(it->second).transpose();
      }
    }
    if (!seen) continue;
    inputs.push_back(std::move(x));
    forecast_rows.push_back(static_cast<Eigen::Index>(r));
  }
  if (inputs.empty()) return f;
  std::vector<const Eigen::MatrixXd*> batch;
  for (const auto& x : inputs) batch.push_back(&x);
  const std::vector<Eigen::MatrixXd> out = model_.forward(batch);
  const int horizon = std::min(steps, model_.predicted_steps());
  for (int s = 0; s < horizon; ++s) {
    for (std::size_t j = 0; j < forecast_rows.size(); ++j) {
      f.embedding[static_cast<std::size_t>(s)].row(forecast_rows[j]) = out[static_cast<std::size_t>(s)].col(static_cast<Eigen::Index>(j)).transpose();
    }
  }
  return f;
}

}  // namespace roadcast::learned

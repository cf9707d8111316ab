#include "learned/stream2_spectrum_predictor.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <unordered_map>

namespace roadcast::learned {

Stream2SpectrumPredictor::Stream2SpectrumPredictor(Stream2Model model, std::string model_id)
    : model_(std::move(model)), model_id_(std::move(model_id)), network_(model_.network()) {}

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
  // Each agent of the newest observation seen at every observed step: its row at each step.
  const forecast::SpectrumObservation& last = history.back();
  std::vector<Eigen::Index> forecast_rows, step_rows;
  for (std::size_t r = 0; r < last.ids.size(); ++r) {
    std::vector<Eigen::Index> found;
    for (int t = 0; t < observed; ++t) {
      const auto it = rows[static_cast<std::size_t>(t)].find(last.ids[r]);
      if (it == rows[static_cast<std::size_t>(t)].end()) break;
      found.push_back(it->second);
    }
    if (static_cast<int>(found.size()) < observed) continue;
    forecast_rows.push_back(static_cast<Eigen::Index>(r));
    step_rows.insert(step_rows.end(), found.begin(), found.end());
  }
  if (forecast_rows.empty()) return f;
  const Eigen::Index b = static_cast<Eigen::Index>(forecast_rows.size());
  Eigen::Ref<Eigen::MatrixXf> x = network_.inputs(observed, b);
  for (Eigen::Index j = 0; j < b; ++j) {
    for (int t = 0; t < observed; ++t) {
      const Eigen::Index row = step_rows[static_cast<std::size_t>(j * observed + t)];
      x.col(t * b + j) = history[first + static_cast<std::size_t>(t)].embedding.row(row).transpose().cast<float>();
    }
  }
  const Eigen::Ref<const Eigen::MatrixXf> out = network_.run();
  const int horizon = std::min(steps, model_.predicted_steps());
  for (int s = 0; s < horizon; ++s) {
    for (Eigen::Index j = 0; j < b; ++j) {
      f.embedding[static_cast<std::size_t>(s)].row(forecast_rows[static_cast<std::size_t>(j)]) = out.col(s * b + j).transpose().cast<double>();
    }
  }
  return f;
}

}  // namespace roadcast::learned

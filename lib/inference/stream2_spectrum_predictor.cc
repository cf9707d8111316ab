#include "inference/stream2_spectrum_predictor.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <unordered_map>

#include "core/stamp.h"
#include "forecast/step_sources.h"

namespace roadcast::inference {

Stream2SpectrumPredictor::Stream2SpectrumPredictor(Stream2Model model, std::string model_id)
    : model_(std::move(model)), model_id_(std::move(model_id)), network_(model_.network()) {}

forecast::SpectrumForecast Stream2SpectrumPredictor::predict(const std::deque<forecast::SpectrumObservation>& history, int steps,
                                                             std::int64_t step_ns) {
  forecast::SpectrumForecast f = persistence_.predict(history, steps, step_ns);
  const int observed = model_.observed_steps();
  const std::int64_t model_step_ns = core::seconds_to_ns(model_.step_s());
  const auto sources = forecast::step_sources(
      history.size(), [&](std::size_t i) { return history[i].stamp_ns; }, observed, model_step_ns);
  if (!sources) return f;
  // Rows of each agent in every observation a step reads.
  std::map<std::size_t, std::unordered_map<core::AgentId, Eigen::Index>> rows;
  for (const forecast::StepSource& s : *sources) {
    for (const std::size_t i : {s.before, s.after}) {
      if (history[i].embedding.cols() != model_.k()) return f;
      if (rows.count(i) != 0) continue;
      auto& r = rows[i];
      r.reserve(history[i].ids.size());
      for (std::size_t row = 0; row < history[i].ids.size(); ++row) r[history[i].ids[row]] = static_cast<Eigen::Index>(row);
    }
  }
  auto row_of = [&](std::size_t observation, core::AgentId id) {
    const auto& r = rows.at(observation);
    const auto it = r.find(id);
    return it == r.end() ? Eigen::Index(-1) : it->second;
  };
  // Each agent of the newest observation seen at every observation its steps read.
  const forecast::SpectrumObservation& last = history.back();
  std::vector<Eigen::Index> forecast_rows, step_rows;  // step_rows: (before, after) per agent per step
  std::vector<Eigen::Index> found;
  for (std::size_t r = 0; r < last.ids.size(); ++r) {
    found.clear();
    for (const forecast::StepSource& s : *sources) {
      const Eigen::Index b = row_of(s.before, last.ids[r]), a = row_of(s.after, last.ids[r]);
      if (b < 0 || a < 0) break;
      found.push_back(b);
      found.push_back(a);
    }
    if (found.size() < 2 * static_cast<std::size_t>(observed)) continue;
    forecast_rows.push_back(static_cast<Eigen::Index>(r));
    step_rows.insert(step_rows.end(), found.begin(), found.end());
  }
  const int horizon = std::min(steps, model_.predicted_steps());
  const Eigen::Index agents = static_cast<Eigen::Index>(forecast_rows.size());
  for (Eigen::Index first = 0; first < agents; first += kAgentsPerPass) {
    const Eigen::Index b = std::min(kAgentsPerPass, agents - first);
    Eigen::Ref<Eigen::MatrixXf> x = network_.inputs(observed, b);
    for (Eigen::Index j = 0; j < b; ++j) {
      for (int t = 0; t < observed; ++t) {
        const forecast::StepSource& s = (*sources)[static_cast<std::size_t>(t)];
        const std::size_t at = 2 * static_cast<std::size_t>((first + j) * observed + t);
        const auto before = history[s.before].embedding.row(step_rows[at]);
        const auto after = history[s.after].embedding.row(step_rows[at + 1]);
        x.col(t * b + j) = (before + s.weight * (after - before)).transpose().cast<float>();
      }
    }
    network_.run();
    for (Eigen::Index j = 0; j < b; ++j) {
      const Eigen::Index row = forecast_rows[static_cast<std::size_t>(first + j)];
      f.methods[static_cast<std::size_t>(row)] = model_id_;
      for (int s = 0; s < horizon; ++s) {
        f.embedding[static_cast<std::size_t>(s)].row(row) = network_.step_outputs(s).col(j).transpose().cast<double>();
      }
    }
  }
  return f;
}

}  // namespace roadcast::inference

#include "train/training_curves.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "eval/svg_line_plot.h"

namespace roadcast::train {
namespace {

// A vertical line at the kept model's step, across the range of the other series.
eval::LineSeries best_marker(const std::vector<eval::LineSeries>& series, int best_step) {
  double low = std::numeric_limits<double>::infinity(), high = -low;
  for (const auto& s : series) {
    for (double y : s.y) {
      if (std::isfinite(y)) {
        low = std::min(low, y);
        high = std::max(high, y);
      }
    }
  }
  eval::LineSeries marker{fmt::format("kept (step {})", best_step), {}, {}, "#888888"};
  if (std::isfinite(low)) marker = {marker.name, {double(best_step), double(best_step)}, {low, high}, marker.colour};
  return marker;
}

}  // namespace

std::string loss_curve_plot(const std::vector<train::CurvePoint>& curve, const std::string& loss_name, int best_step) {
  eval::LineSeries train{"training " + loss_name, {}, {}}, validation{"validation " + loss_name, {}, {}};
  for (const auto& p : curve) {
    if (std::isfinite(p.train_loss)) {
      train.x.push_back(p.step);
      train.y.push_back(p.train_loss);
    }
    validation.x.push_back(p.step);
    validation.y.push_back(p.validation.loss);
  }
  std::vector<eval::LineSeries> series = {train, validation};
  series.push_back(best_marker(series, best_step));
  return eval::svg_line_plot("Training and validation loss", "optimizer step", loss_name, series);
}

std::string error_curve_plot(const std::vector<train::CurvePoint>& curve, int best_step) {
  std::vector<eval::LineSeries> series;
  for (const auto& p : curve) {
    for (const auto& [name, value] : p.validation.errors) {
      auto it = std::find_if(series.begin(), series.end(), [&](const eval::LineSeries& s) { return s.name == "validation " + name; });
      if (it == series.end()) it = series.insert(series.end(), eval::LineSeries{"validation " + name, {}, {}});
      it->x.push_back(p.step);
      it->y.push_back(value);
    }
  }
  if (series.empty()) return "";
  series.push_back(best_marker(series, best_step));
  return eval::svg_line_plot("Validation errors", "optimizer step", "metres", series);
}

}  // namespace roadcast::train

#include "eval/eval_plots.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "behavior/behavior_rule.h"
#include "eval/svg_line_plot.h"
#include "eval/svg_scene_plot.h"
#include "eval/trajectory_evaluation.h"
#include "offline/graph_stage_run.h"
#include "offline/style_accuracy.h"

namespace roadcast::eval {
namespace {

const char* colour_of(behavior::BehaviorLabel label) {
  switch (label) {
    case behavior::BehaviorLabel::kOverspeeding:
      return "#d62728";
    case behavior::BehaviorLabel::kNeutral:
      return "#7f7f7f";
    case behavior::BehaviorLabel::kUnderspeeding:
      return "#1f77b4";
    default:
      return "#bcbd22";
  }
}

}  // namespace

std::string rmse_plot(const report::EvalReport& report) {
  std::vector<LineSeries> series;
  if (report.splits_size() > 0) {
    for (const report::MethodScore& m : report.splits(0).methods()) {
      LineSeries s{m.method(), {}, {}};
      for (int k = 0; k < m.rmse_m_size(); ++k) {
        s.x.push_back((k + 1) * report.step_s());
        s.y.push_back(m.rmse_m(k));
      }
      series.push_back(std::move(s));
    }
  }
  return svg_line_plot(report.dataset() + ": RMSE against horizon (test split)", "horizon (s)", "RMSE (m)", series);
}

std::string theta_plot(const core::Scene& scene, const data::SelectedScenes& selected, const config::InspectConfig& config,
                       const report::BehaviorReport& behavior, std::size_t max_agents) {
  std::map<core::AgentId, LineSeries> by_agent;
  for (const auto& r : offline::run_graph_stage(scene, config).rates) {
    auto it = by_agent.find(r.agent);
    if (it == by_agent.end()) {
      if (by_agent.size() >= max_agents) continue;
      it = by_agent.emplace(r.agent, LineSeries{"", {}, {}, "", false}).first;
    }
    it->second.x.push_back(static_cast<double>(r.frame_index) * scene.step_s());
    it->second.y.push_back(r.rate(config.behavior().variant()));
  }
  const auto styles = selected.styles.find(scene.name);
  const behavior::Thresholds truth{behavior.truth_lambda1(), behavior.truth_lambda2()};
  std::vector<LineSeries> series;
  for (auto& [id, s] : by_agent) {
    behavior::BehaviorLabel label = behavior::classify(s.y.back(), truth);
    if (styles != selected.styles.end()) label = offline::label_of_style(styles->second.at(id));
    s.colour = colour_of(label);
    series.push_back(std::move(s));
  }
  for (auto label : {behavior::BehaviorLabel::kOverspeeding, behavior::BehaviorLabel::kNeutral, behavior::BehaviorLabel::kUnderspeeding}) {
    series.push_back({std::string(behavior::behavior_label_name(label)), {}, {}, colour_of(label), true});
  }
  return svg_line_plot(scene.name + ": theta' per agent (" +
                           (styles != selected.styles.end() ? "coloured by true style" : "coloured by the rule on its last theta'") + ")",
                       "time (s)", "theta' (1/s)", series);
}

std::string forecast_plot(const core::Scene& scene, const data::WindowOptions& options,
                          const std::vector<forecast::TrajectoryPredictor*>& methods, std::size_t max_agents) {
  const auto windows = windows_of({scene}, options);
  std::map<std::int64_t, std::vector<const data::TrajectoryWindow*>> by_start;
  for (const auto& w : windows) by_start[w.first_index].push_back(&w);
  std::vector<const data::TrajectoryWindow*> chosen;
  for (const auto& [start, ws] : by_start)
    if (ws.size() > chosen.size()) chosen = ws;
  // The agents nearest the first one, so the plot shows a neighbourhood rather than a whole road.
  if (!chosen.empty()) {
    const Eigen::Vector2d centre = chosen.front()->observed_m.rightCols<1>();
    std::sort(chosen.begin(), chosen.end(), [&](const auto* a, const auto* b) {
      return (a->observed_m.template rightCols<1>() - centre).norm() < (b->observed_m.template rightCols<1>() - centre).norm();
    });
  }
  if (chosen.size() > max_agents) chosen.resize(max_agents);
  std::vector<SceneAgentPlot> agents;
  for (const auto* w : chosen) agents.push_back({w->observed_m, w->future_m, {}});
  std::vector<std::string> names;
  for (forecast::TrajectoryPredictor* p : methods) {
    names.push_back(p->method());
    const WindowTracks t = window_tracks(chosen, scene.step_ns, p->neighbour_reach().reads());
    const auto f = p->predict(t.track_pointers, {scene.step_ns, options.predicted}, t.neighbour_pointers);
    for (std::size_t k = 0; k < chosen.size(); ++k)
      agents[k].forecasts.push_back(f[k] ? f[k]->most_likely().steps : forecast::GaussianSteps{});
  }
  std::vector<int> ellipses;
  for (int s = 1; s <= options.predicted; ++s) {
    const double t = s * scene.step_s();
    if (std::abs(t - std::round(t)) < 1e-6) ellipses.push_back(s - 1);
  }
  return svg_scene_plot(
      scene.name + ": forecasts from frame " + (chosen.empty() ? std::string("-") : std::to_string(chosen.front()->first_index)), names,
      agents, ellipses);
}

}  // namespace roadcast::eval

#include "view/scene_update.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include "view/scene_primitives.h"

namespace roadcast::view {
namespace {

Color color_of(behavior::BehaviorLabel label) {
  switch (label) {
    case behavior::BehaviorLabel::kOverspeeding:
      return {0.90, 0.20, 0.15, 0.9};
    case behavior::BehaviorLabel::kNeutral:
      return {0.55, 0.55, 0.55, 0.9};
    case behavior::BehaviorLabel::kUnderspeeding:
      return {0.15, 0.40, 0.90, 0.9};
    case behavior::BehaviorLabel::kUnknown:
      break;
  }
  return {0.95, 0.95, 0.95, 0.6};
}
constexpr Color kModeColor{0.1, 0.7, 0.3, 1.0};  // alpha by the mode's probability
constexpr Color kEllipseColor{0.1, 0.7, 0.3, 0.6};
constexpr Color kEdgeColor{0.9, 0.8, 0.2, 0.5};

std::string agent_entity_id(const std::string& source_id, core::AgentId id) { return source_id + "/agent/" + std::to_string(id); }

// Beyond it a forecast's coordinate or spread is garbage (core::ValidationLimits's bound on
// agents'), and its ellipse's points could overflow.
constexpr double kMaxDrawable_m = 1e7;

// A mode that cannot be drawn (a hostile or broken forecast) is left out: JSON has no NaN.
bool drawable(const forecast::TrajectoryMode& m) {
  if (!std::isfinite(m.probability)) return false;
  const auto coordinate = [](double v) { return std::abs(v) <= kMaxDrawable_m; };  // false for NaN
  const auto spread = [](double v) { return v >= 0 && v <= kMaxDrawable_m; };
  for (std::size_t s = 0; s < m.steps.size(); ++s) {
    const forecast::GaussianStep g = m.steps[s];
    if (!coordinate(g.mean_x_m) || !coordinate(g.mean_y_m) || !spread(g.sigma_x_m) || !spread(g.sigma_y_m) || !(std::abs(g.rho) <= 1)) {
      return false;
    }
  }
  return true;
}

// The 2σ ellipse of a bivariate Gaussian: the unit circle through the covariance's square root.
void ellipse(JsonWriter& w, const forecast::GaussianStep& g, int n) {
  begin_line(w, kLineLoop, 0.04);
  const double sx = 2 * g.sigma_x_m, sy = 2 * g.sigma_y_m, r = g.rho;
  const double q = std::sqrt(std::max(0.0, 1 - r * r));
  for (int i = 0; i < n; ++i) {
    const double t = 2 * std::numbers::pi * i / n;
    const double u = std::cos(t), v = std::sin(t);
    write_line_point(w, g.mean_x_m + sx * u, g.mean_y_m + sy * (r * u + q * v));
  }
  end_line(w, kEllipseColor);
}

void agent_entity(JsonWriter& w, const ViewFrame& f, const core::Agent& a, const forecast::AgentForecast* forecast, const SceneOptions& o) {
  const auto found = f.labels.find(a.id);
  const behavior::BehaviorLabel label = found == f.labels.end() ? behavior::BehaviorLabel::kUnknown : found->second;
  begin_entity(w, agent_entity_id(f.source_id, a.id), f.frame.stamp_ns, o.frame_id);
  write_key_value(w, "class", core::agent_class_name(a.cls));
  write_key_value(w, "behavior", behavior::behavior_label_name(label));
  end_metadata(w);
  w.begin_object().key("pose");
  write_pose(w, a.x_m, a.y_m, o.box_height_m / 2, a.heading_rad);
  w.key("size");
  write_point(w, a.length_m, a.width_m, o.box_height_m);
  w.key("color");
  write_color(w, color_of(label));
  w.end_object();
  cubes_to_lines(w);
  if (forecast != nullptr) {
    for (const forecast::TrajectoryMode& m : forecast->modes) {
      if (!drawable(m)) continue;
      begin_line(w, kLineStrip, 0.08);
      write_line_point(w, a.x_m, a.y_m);
      for (std::size_t s = 0; s < m.steps.size(); ++s) write_line_point(w, m.steps[s].mean_x_m, m.steps[s].mean_y_m);
      Color c = kModeColor;
      c.a = 0.2 + 0.8 * std::clamp(m.probability, 0.0, 1.0);
      end_line(w, c);
    }
    // The most likely mode is first (the trajectory stream sorts them).
    const auto& modes = forecast->modes;
    if (!modes.empty() && drawable(modes.front()) && f.step_ns > 0) {
      const forecast::TrajectoryMode& best = modes.front();
      for (const double h : o.ellipse_horizons_s) {
        const double step = std::round(h * 1e9 / static_cast<double>(f.step_ns));
        if (step < 1 || step > static_cast<double>(best.steps.size())) continue;
        ellipse(w, best.steps[static_cast<std::size_t>(step) - 1], o.ellipse_points);
      }
    }
  }
  end_entity(w);
}

void frame_entity(JsonWriter& w, const ViewFrame& f, const SceneOptions& o) {
  std::unordered_map<core::AgentId, const core::Agent*> agent_of;
  for (const core::Agent& a : f.frame.agents) agent_of[a.id] = &a;
  begin_entity(w, f.source_id + "/frame", f.frame.stamp_ns, o.frame_id);
  write_key_value(w, "source_id", f.source_id);
  write_key_value(w, "sequence", std::to_string(f.sequence));
  write_key_value(w, "stamp_ns", std::to_string(f.frame.stamp_ns));
  write_key_value(w, "agents", std::to_string(f.frame.agents.size()));
  write_key_value(w, "graph", f.has_graph ? std::to_string(f.edges.size()) + " edges" : "none");
  write_key_value(
      w, "forecast_shards",
      f.forecast_shard_count == 0 ? "none" : std::to_string(f.forecast_shards_in) + "/" + std::to_string(f.forecast_shard_count));
  write_key_value(w, "labels", f.has_labels ? "yes" : "none");
  end_metadata(w);
  cubes_to_lines(w);
  begin_line(w, kLineList, 0.03);
  for (const auto& [i, j] : f.edges) {
    const auto a = agent_of.find(i), b = agent_of.find(j);
    if (a == agent_of.end() || b == agent_of.end()) continue;  // an edge to an agent not in the frame
    write_line_point(w, a->second->x_m, a->second->y_m, 0.05);
    write_line_point(w, b->second->x_m, b->second->y_m, 0.05);
  }
  end_line(w, kEdgeColor);
  end_entity(w);
}

}  // namespace

std::string scene_update(const ViewFrame& f, const SceneOptions& o) {
  std::unordered_map<core::AgentId, const forecast::AgentForecast*> forecast_of;
  for (const auto& a : f.forecasts) forecast_of[a.id] = &a;
  JsonWriter w;
  w.reserve(4096 + f.frame.agents.size() * 12'000);
  w.begin_object().key("deletions").begin_array();
  for (const core::AgentId id : f.vanished) {
    w.begin_object().key("timestamp");
    write_time(w, f.frame.stamp_ns);
    w.key("type").value(0).key("id").value(agent_entity_id(f.source_id, id)).end_object();  // 0: by id
  }
  w.end_array().key("entities").begin_array();
  for (const core::Agent& a : f.frame.agents) {
    const auto it = forecast_of.find(a.id);
    agent_entity(w, f, a, it == forecast_of.end() ? nullptr : it->second, o);
  }
  frame_entity(w, f, o);
  w.end_array().end_object();
  return w.take();
}

}  // namespace roadcast::view

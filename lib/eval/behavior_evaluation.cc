#include "eval/behavior_evaluation.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <unordered_map>

#include <fmt/format.h>

#include "behavior/behavior_features.h"
#include "behavior/confusion_matrix.h"
#include "behavior/threshold_calibration.h"
#include "eval/scene_behavior_features.h"
#include "graph/traffic_graph.h"
#include "offline/style_accuracy.h"

namespace roadcast::eval {
namespace {

using behavior::BehaviorLabel;

// Speed of every agent at every frame over the `span` frames before (fewer where it appeared later).
std::map<std::int64_t, std::unordered_map<core::AgentId, double>> speeds(const core::Scene& scene, int span) {
  std::map<std::int64_t, std::unordered_map<core::AgentId, Eigen::Vector2d>> at;
  for (const core::Frame& f : scene.frames) {
    for (const core::Agent& a : f.agents) at[f.index][a.id] = {a.x_m, a.y_m};
  }
  std::map<std::int64_t, std::unordered_map<core::AgentId, double>> out;
  for (const auto& [index, agents] : at) {
    for (const auto& [id, p] : agents) {
      for (int back = span; back >= 1; --back) {
        const auto earlier = at.find(index - back);
        if (earlier == at.end()) continue;
        const auto q = earlier->second.find(id);
        if (q == earlier->second.end()) continue;
        out[index][id] = (p - q->second).norm() / (back * scene.step_s());
        break;
      }
    }
  }
  return out;
}

BehaviorLabel truth_of(const BehaviorWindow& w, const behavior::Thresholds& future_rule) {
  if (w.style) return offline::label_of_style(*w.style);
  return w.theta_rate_future ? behavior::classify(w.theta_rate_future, future_rule) : BehaviorLabel::kUnknown;
}

// Both methods are scored on the same windows: a defined truth, theta' and relative speed.
bool comparable(const BehaviorWindow& w, const behavior::Thresholds& future_rule) {
  return truth_of(w, future_rule) != BehaviorLabel::kUnknown && w.theta_rate_observed && w.relative_speed;
}

void fill_confusion(const behavior::ConfusionMatrix& m, report::BehaviorScore& s) {
  s.set_windows(static_cast<std::uint64_t>(m.total()));
  s.set_weighted_accuracy(m.weighted_accuracy());
  for (BehaviorLabel t : {BehaviorLabel::kOverspeeding, BehaviorLabel::kNeutral, BehaviorLabel::kUnderspeeding}) {
    for (BehaviorLabel p :
         {BehaviorLabel::kOverspeeding, BehaviorLabel::kNeutral, BehaviorLabel::kUnderspeeding, BehaviorLabel::kUnknown}) {
      s.add_confusion(static_cast<std::uint64_t>(m.count(t, p)));
    }
  }
}

report::BehaviorScore score(const std::string& method, const std::vector<BehaviorWindow>& train, const std::vector<BehaviorWindow>& test,
                            const behavior::Thresholds& future_rule, std::optional<double> BehaviorWindow::*input) {
  std::vector<behavior::LabelledRate> calibration;
  for (const BehaviorWindow& w : train) {
    const BehaviorLabel t = truth_of(w, future_rule);
    if (t != BehaviorLabel::kUnknown && w.*input) calibration.push_back({*(w.*input), t});
  }
  report::BehaviorScore s;
  s.set_method(method);
  if (calibration.empty()) return s;
  const behavior::Thresholds th = behavior::calibrate_thresholds(calibration).thresholds;
  s.set_thresholds(fmt::format("lambda1 {:.4g}, lambda2 {:.4g}", th.lambda1, th.lambda2));
  behavior::ConfusionMatrix m;
  for (const BehaviorWindow& w : test) {
    if (comparable(w, future_rule)) m.add(truth_of(w, future_rule), behavior::classify(w.*input, th));
  }
  fill_confusion(m, s);
  return s;
}

report::BehaviorScore score_classifier(const inference::BehaviorClassifierModel& classifier, const std::string& model_id,
                                       const std::vector<BehaviorWindow>& test, const behavior::Thresholds& future_rule) {
  report::BehaviorScore s;
  s.set_method("learned: " + model_id);
  behavior::ConfusionMatrix m;
  std::vector<const BehaviorWindow*> scored;  // comparable, with features: through the network in one pass
  for (const BehaviorWindow& w : test) {
    if (!comparable(w, future_rule)) continue;
    if (w.features) {
      scored.push_back(&w);
    } else {
      m.add(truth_of(w, future_rule), BehaviorLabel::kUnknown);
    }
  }
  Eigen::MatrixXd features(static_cast<Eigen::Index>(behavior::kBehaviorFeatureCount), static_cast<Eigen::Index>(scored.size()));
  for (std::size_t k = 0; k < scored.size(); ++k) features.col(static_cast<Eigen::Index>(k)) = *scored[k]->features;
  const Eigen::MatrixXd p = classifier.probabilities(features);
  for (std::size_t k = 0; k < scored.size(); ++k) {
    m.add(truth_of(*scored[k], future_rule), inference::most_likely(p.col(static_cast<Eigen::Index>(k))));
  }
  fill_confusion(m, s);
  return s;
}

}  // namespace

std::vector<BehaviorWindow> behavior_windows(const std::vector<core::Scene>& scenes, const std::vector<data::TrajectoryWindow>& windows,
                                             const data::SelectedScenes& selected, const config::InspectConfig& config) {
  const auto variant = config.behavior().variant();
  std::map<std::string, const core::Scene*> scene_of;
  for (const core::Scene& s : scenes) scene_of[s.name] = &s;
  // Per scene: the graph stage's theta' and the speeds, computed once; per frame the graph and the
  // classifier's features of every agent (windows of many agents end on the same frame).
  std::map<std::string, std::unique_ptr<SceneBehaviorFeatures>> features_of_scene;
  std::map<std::string, std::map<std::int64_t, std::unordered_map<core::AgentId, double>>> speed;
  std::map<std::pair<std::string, std::int64_t>, graph::TrafficGraph> graphs;
  std::map<std::pair<std::string, std::int64_t>, std::unordered_map<core::AgentId, Eigen::VectorXd>> features_at;
  std::vector<BehaviorWindow> out;
  out.reserve(windows.size());
  for (const data::TrajectoryWindow& w : windows) {
    const core::Scene& scene = *scene_of.at(w.scene);
    const int observed = static_cast<int>(w.observed_m.cols()), predicted = static_cast<int>(w.future_m.cols());
    auto& scene_features = features_of_scene[w.scene];
    if (!scene_features) {
      scene_features = std::make_unique<SceneBehaviorFeatures>(scene, config, observed);
      speed[w.scene] = speeds(scene, observed - 1);
    }
    BehaviorWindow b;
    const std::int64_t last = w.first_index + observed - 1;
    const auto rate = [&](std::int64_t frame) -> std::optional<double> {
      const ObservedThetaRates r = scene_features->theta_rates(frame, w.agent);
      return variant == config::BehaviorConfig::WEIGHTED_DEGREE ? r.weighted_degree : r.distinct_neighbours;
    };
    b.theta_rate_observed = rate(last);
    b.theta_rate_future = rate(last + predicted);
    if (auto st = selected.styles.find(w.scene); st != selected.styles.end()) {
      if (auto s = st->second.find(w.agent); s != st->second.end()) b.style = s->second;
    }
    auto at = features_at.find({w.scene, last});
    if (at == features_at.end()) at = features_at.emplace(std::make_pair(w.scene, last), scene_features->at(last)).first;
    if (const auto f = at->second.find(w.agent); f != at->second.end()) b.features = f->second;
    // Own speed over the observed window against the mean of the DGG neighbours' at its last frame.
    const auto& v = speed.at(w.scene);
    const core::Frame* frame = scene.frame_at(last);
    const auto speeds_now = v.find(last);
    if (frame != nullptr && speeds_now != v.end()) {
      const double own = (w.observed_m.col(observed - 1) - w.observed_m.col(0)).norm() / ((observed - 1) * scene.step_s());
      auto cached = graphs.find({w.scene, last});
      if (cached == graphs.end())
        cached = graphs.emplace(std::make_pair(w.scene, last), graph::build_traffic_graph(*frame, config.graph()).value()).first;
      const graph::TrafficGraph& g = cached->second;
      int row = -1;
      for (int r = 0; r < g.size(); ++r)
        if (g.ids[static_cast<std::size_t>(r)] == w.agent) row = r;
      double sum = 0;
      int n = 0;
      for (const graph::Edge& e : g.edges) {
        if (e.i != row && e.j != row) continue;
        const auto other = speeds_now->second.find(g.ids[static_cast<std::size_t>(e.i == row ? e.j : e.i)]);
        if (other != speeds_now->second.end()) sum += other->second, ++n;
      }
      if (n > 0 && sum > 0) b.relative_speed = own / (sum / n) - 1.0;
    }
    out.push_back(b);
  }
  return out;
}

report::BehaviorReport evaluate_behavior(const std::vector<BehaviorWindow>& train, const std::vector<BehaviorWindow>& test,
                                         const inference::BehaviorClassifierModel* classifier, const std::string& model_id) {
  report::BehaviorReport r;
  const bool styles = std::any_of(test.begin(), test.end(), [](const BehaviorWindow& w) { return w.style.has_value(); });
  // Tertiles of the training windows' future theta': the truth's thresholds on recordings.
  std::vector<double> rates;
  for (const BehaviorWindow& w : train)
    if (w.theta_rate_future) rates.push_back(*w.theta_rate_future);
  behavior::Thresholds future_rule;
  if (!rates.empty()) {
    std::sort(rates.begin(), rates.end());
    // Midway between a tertile's value and the next larger one, so ties (many agents meet no new
    // neighbour: theta' = 0) fall on one side instead of leaving a class empty.
    const auto between = [&](std::size_t q) {
      const auto next = std::upper_bound(rates.begin(), rates.end(), rates[q]);
      return next == rates.end() ? rates[q] : 0.5 * (rates[q] + *next);
    };
    future_rule = {between(rates.size() * 2 / 3), between(rates.size() / 3)};
  }
  r.set_truth(styles ? std::string("the synthetic drivers' true styles")
                     : fmt::format("the rule on the true future graphs (theta' at the last future frame; thresholds from the "
                                   "training tertiles: under below {:.4g}, over above {:.4g})",
                                   future_rule.lambda2, future_rule.lambda1));
  r.set_truth_lambda1(future_rule.lambda1);
  r.set_truth_lambda2(future_rule.lambda2);
  std::uint64_t defined = 0;
  for (const BehaviorWindow& w : test) defined += truth_of(w, future_rule) != BehaviorLabel::kUnknown;
  r.set_windows(defined);  // the methods' own counts say how many of these had theta' and neighbours
  *r.add_methods() = score("rule on theta' (held by stream 2)", train, test, future_rule, &BehaviorWindow::theta_rate_observed);
  *r.add_methods() = score("baseline: speed against the neighbours'", train, test, future_rule, &BehaviorWindow::relative_speed);
  if (classifier != nullptr) *r.add_methods() = score_classifier(*classifier, model_id, test, future_rule);
  return r;
}

}  // namespace roadcast::eval

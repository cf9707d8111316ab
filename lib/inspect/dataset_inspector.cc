#include "inspect/dataset_inspector.h"

#include <algorithm>
#include <chrono>
#include <set>

#include "behavior/behavior_rule.h"
#include "data/synthetic_scene.h"
#include "inspect/distribution.h"
#include "offline/graph_stage_run.h"
#include "offline/style_accuracy.h"

namespace roadcast::inspect {
namespace {

void append(std::vector<double>& to, const std::vector<double>& from) { to.insert(to.end(), from.begin(), from.end()); }

report::DatasetReport summarize_scenes(const std::string& path, const std::string& format, const std::vector<core::Scene>& scenes,
                                       const std::vector<offline::GraphStageRun>& runs, const core::ReadReport& read,
                                       const config::InspectConfig& config) {
  report::DatasetReport r;
  r.set_path(path);
  r.set_format(format);
  r.set_scenes(static_cast<std::int64_t>(scenes.size()));
  std::vector<double> steps, per_frame, edges, components, largest, us, rates;
  std::int64_t frames = 0, agents = 0;
  for (const core::Scene& s : scenes) {
    frames += static_cast<std::int64_t>(s.frames.size());
    steps.push_back(s.step_s());
    if (s.irregular()) r.set_irregular_scenes(r.irregular_scenes() + 1);
    std::map<core::AgentId, core::AgentClass> classes;
    for (const core::Frame& f : s.frames) {
      per_frame.push_back(static_cast<double>(f.agents.size()));
      for (const core::Agent& a : f.agents) classes.emplace(a.id, a.cls);
    }
    agents += static_cast<std::int64_t>(classes.size());
    for (const auto& [id, cls] : classes) (*r.mutable_agents_by_class())[std::string(core::agent_class_name(cls))] += 1;
  }
  const behavior::Thresholds thresholds{config.behavior().lambda1(), config.behavior().lambda2()};
  std::int64_t over_edge_limit = 0;
  for (const offline::GraphStageRun& run : runs) {
    over_edge_limit += run.frames_over_edge_limit;
    append(edges, run.edges);
    append(components, run.components);
    append(largest, run.largest_component);
    append(us, run.process_us);
    for (const offline::ThetaRateSample& s : run.rates) {
      const double rate = s.rate(config.behavior().variant());
      rates.push_back(rate);
      (*r.mutable_behavior_labels())[std::string(behavior::behavior_label_name(behavior::classify(rate, thresholds)))] += 1;
    }
  }
  r.set_frames(frames);
  r.set_agents(agents);
  r.set_step_s(summarize(steps).median());
  *r.mutable_agents_per_frame() = summarize(per_frame);
  *r.mutable_edges_per_frame() = summarize(edges);
  *r.mutable_components_per_frame() = summarize(components);
  *r.mutable_largest_component() = summarize(largest);
  *r.mutable_graph_and_spectrum_us_per_frame() = summarize(us);
  *r.mutable_theta_rate() = summarize(rates);
  r.set_read_errors(read.error_count);
  for (const auto& e : read.errors) {
    if (r.first_read_errors_size() < 10) r.add_first_read_errors(e);
  }
  core::RejectionCounts rejected = read.rejected;
  rejected.add(core::RejectReason::kTooManyEdges, over_edge_limit);
  for (int i = 0; i < core::kRejectReasonCount; ++i) {
    const auto reason = static_cast<core::RejectReason>(i);
    if (rejected.count(reason) > 0) {
      (*r.mutable_rejected_by_reason())[std::string(core::reject_reason_name(reason))] = rejected.count(reason);
    }
  }
  return r;
}

}  // namespace

report::DatasetReport inspect_scenes(const std::string& path, const std::string& format, const std::vector<core::Scene>& scenes,
                                     const core::ReadReport& read, const config::InspectConfig& config) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<offline::GraphStageRun> runs;
  runs.reserve(scenes.size());
  for (const core::Scene& s : scenes) runs.push_back(offline::run_graph_stage(s, config));
  report::DatasetReport r = summarize_scenes(path, format, scenes, runs, read, config);
  r.set_seconds(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return r;
}

report::DatasetReport inspect_synthetic(const config::InspectConfig& config) {
  const auto start = std::chrono::steady_clock::now();
  const data::SyntheticScene scene = data::generate_synthetic_scene(config.synthetic());
  config::SyntheticConfig calibration_config = config.synthetic();
  calibration_config.set_seed(config.synthetic().seed() + config.calibration_seed_offset());
  const data::SyntheticScene calibration = data::generate_synthetic_scene(calibration_config);

  const offline::GraphStageRun run = offline::run_graph_stage(scene.scene, config);
  const offline::GraphStageRun calibration_run = offline::run_graph_stage(calibration.scene, config);
  report::DatasetReport r = summarize_scenes(scene.scene.name, "synthetic", {scene.scene}, {run}, {}, config);
  for (const auto variant : {config::BehaviorConfig::DISTINCT_NEIGHBOURS, config::BehaviorConfig::WEIGHTED_DEGREE}) {
    *r.add_synthetic_accuracy() = offline::style_accuracy(calibration_run, calibration.styles, run, scene.styles, variant);
  }
  r.set_seconds(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return r;
}

}  // namespace roadcast::inspect

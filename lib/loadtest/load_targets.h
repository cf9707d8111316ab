// Issue 5's targets, checked against a load test report: latency and drops at 270 agents and
// 10 Hz, the Lyft scene's sustained rate through all four stages, and the per-frame compute
// budgets of the graph stage and trajectory inference (Google Benchmark medians).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "loadtest_report.pb.h"

namespace roadcast::loadtest {

std::vector<report::TargetCheck> check_targets(const report::LoadTestReport& report);

// What an output's latency is made of: the topics whose payloads cross a process boundary on
// its way, and the services that compute it.
struct TopicPath {
  std::vector<std::string> hops;
  std::vector<std::string> stages;
};
// nullptr for a topic no stage computes (rc/agents).
const TopicPath* topic_path(const std::string& topic);

// What a case spent on a topic's path: its bare hops (the floor's p50 at their payload sizes) and
// its stages' compute (each stage's slowest worker, at p50 and p99); nullopt when the topic has no
// path or the case lacks a hop's floor or a stage.
struct PathCost {
  double hops_p50_ms = 0;
  double compute_p50_ms = 0;
  double compute_p99_ms = 0;
};
std::optional<PathCost> path_cost(const report::LoadCase& c, const std::string& topic);

// The completed case of that name (one with topics), and a case's figures for a topic; nullptr
// when there is none.
const report::LoadCase* find_case(const report::LoadTestReport& r, const std::string& name);
const report::TopicLoad* find_topic(const report::LoadCase& c, const std::string& topic);

// The output topics whose frames count for "through all four stages".
inline const std::vector<const char*>& stage_topics() {
  static const std::vector<const char*> topics = {"rc/graph", "rc/trajectory_forecast", "rc/spectrum_forecast", "rc/behavior"};
  return topics;
}

}  // namespace roadcast::loadtest

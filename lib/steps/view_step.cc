#include "steps/view_step.h"

#include <spdlog/spdlog.h>

#include "steps/agent_frame_conversion.h"
#include "steps/trajectory_conversion.h"
#include "steps/view_conversion.h"
#include "util/printable.h"

namespace roadcast::steps {

ViewStep::ViewStep(const view::AssemblyLimits& limits, std::size_t max_source_id_length, core::ReceiverClock clock,
                   std::function<bool()> scenes_wanted)
    : max_source_id_length_(max_source_id_length),
      scenes_wanted_(std::move(scenes_wanted)),
      assembly_(limits, clock),
      log_(1'000'000'000, clock) {}

std::vector<std::string> ViewStep::process(const ::roadcast_msgs::msg::AgentFrame& s) {
  if (oversized(s.source_id(), "agents")) return {};
  core::Frame frame = to_core_frame(s);
  const core::ValidationResult v = validator_.validate(frame);
  if (!v.frame_accepted) {
    refuse(s.source_id(), "agents", v.rejections.front().detail);
    return {};
  }
  counts_.agents_refused += v.rejections.size();
  return show(assembly_.add_agents(s.source_id(), s.sequence_number(), std::move(frame)));
}

std::vector<std::string> ViewStep::process(const ::roadcast_msgs::msg::TrafficGraph& s) {
  if (oversized(s.source_id(), "graph")) return {};
  auto edges = graph_edges(s);
  if (!edges) {
    refuse(s.source_id(), "graph", edges.error());
    return {};
  }
  return show(assembly_.add_graph(s.source_id(), s.stamp_ns(), s.sequence_number(), std::move(*edges)));
}

std::vector<std::string> ViewStep::process(const ::roadcast_msgs::msg::TrajectoryForecast& s) {
  if (oversized(s.source_id(), "trajectory forecast")) return {};
  auto part = to_forecast_part(s);
  if (!part) {
    refuse(s.source_id(), "trajectory forecast", part.error());
    return {};
  }
  return show(assembly_.add_forecast(std::move(*part)));
}

std::vector<std::string> ViewStep::process(const ::roadcast_msgs::msg::BehaviorForecast& s) {
  if (oversized(s.source_id(), "behavior")) return {};
  return show(assembly_.add_labels(s.source_id(), s.stamp_ns(), s.sequence_number(), behavior_labels(s)));
}

std::vector<std::string> ViewStep::expire() { return show(assembly_.expire()); }

ViewStep::Counts ViewStep::counts() const {
  Counts c = counts_;
  c.assembly = assembly_.counts();
  return c;
}

std::vector<std::string> ViewStep::show(const std::vector<view::ViewFrame>& frames) {
  std::vector<std::string> scenes;
  counts_.frames_shown += frames.size();
  if (frames.empty() || !scenes_wanted_()) return scenes;
  for (const view::ViewFrame& f : frames) scenes.push_back(view::scene_update(f));
  return scenes;
}

bool ViewStep::oversized(const std::string& source_id, const char* what) {
  if (source_id.size() <= max_source_id_length_) return false;
  refuse(source_id, what, fmt::format("source id of {} bytes, limit {} (oversized_source_id)", source_id.size(), max_source_id_length_));
  return true;
}

void ViewStep::refuse(const std::string& source_id, const char* what, const std::string& why) {
  ++counts_.samples_refused;
  if (auto left_out = log_.admit(what)) {
    spdlog::warn("{} of source \"{}\" refused: {}{}", what, util::printable(source_id), util::printable(why, 256),
                 runtime::LogLimiter::left_out(*left_out));
  }
}

}  // namespace roadcast::steps

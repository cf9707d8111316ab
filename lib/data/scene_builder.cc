#include "data/scene_builder.h"

#include <algorithm>
#include <cmath>

#include "core/frame_validator.h"

namespace roadcast::data {
namespace {

std::int64_t median_step(const std::vector<std::int64_t>& stamps) {
  std::vector<std::int64_t> d;
  for (std::size_t i = 1; i < stamps.size(); ++i) d.push_back(stamps[i] - stamps[i - 1]);
  if (d.empty()) return 0;
  std::nth_element(d.begin(), d.begin() + d.size() / 2, d.end());
  return d[d.size() / 2];
}

}  // namespace

SceneBuilder::SceneBuilder(std::string name, std::int64_t nominal_step_ns) : name_(std::move(name)), nominal_step_ns_(nominal_step_ns) {}

void SceneBuilder::add(std::int64_t stamp_ns, const std::string& source_id, core::Agent agent, std::int64_t line) {
  auto [it, inserted] = ids_.try_emplace(source_id, static_cast<core::AgentId>(names_.size() + 1));
  if (inserted) names_.push_back(source_id);
  agent.id = it->second;
  rows_.push_back({stamp_ns, agent, line});
}

core::Scene SceneBuilder::build(core::ReadReport& report) {
  core::Scene scene;
  scene.name = name_;
  for (std::size_t i = 0; i < names_.size(); ++i) scene.source_ids[i + 1] = names_[i];
  std::stable_sort(rows_.begin(), rows_.end(), [](const Row& a, const Row& b) { return a.stamp_ns < b.stamp_ns; });
  std::vector<std::int64_t> stamps;
  for (const Row& r : rows_) {
    if (stamps.empty() || stamps.back() != r.stamp_ns) stamps.push_back(r.stamp_ns);
  }
  scene.step_ns = nominal_step_ns_ > 0 ? nominal_step_ns_ : median_step(stamps);
  if (stamps.empty()) return scene;
  if (scene.step_ns <= 0) scene.step_ns = 1;  // a single frame: any step will do
  const std::int64_t start = stamps.front();

  core::FrameValidator validator;
  std::size_t r = 0;
  while (r < rows_.size()) {
    core::Frame frame;
    frame.stamp_ns = rows_[r].stamp_ns;
    const double grid = static_cast<double>(frame.stamp_ns - start) / static_cast<double>(scene.step_ns);
    frame.index = std::llround(grid);
    std::unordered_map<core::AgentId, std::int64_t> line_of;
    const std::size_t first = r;
    for (; r < rows_.size() && rows_[r].stamp_ns == frame.stamp_ns; ++r) {
      frame.agents.push_back(rows_[r].agent);
      line_of.emplace(rows_[r].agent.id, rows_[r].line);
    }
    if (!scene.frames.empty() && frame.index <= scene.frames.back().index) {
      report.error(name_, rows_[first].line,
                   "frame at stamp " + std::to_string(frame.stamp_ns) + " ns falls on the grid slot of the previous frame; frame skipped");
      ++scene.skipped_frames;
      continue;
    }
    if (std::abs(grid - static_cast<double>(frame.index)) > 0.25) ++scene.off_grid_frames;
    frame.sequence = scene.frames.size();
    const core::ValidationResult v = validator.validate(frame);
    for (const core::Rejection& rej : v.rejections) {
      const std::int64_t line = rej.agent ? line_of[*rej.agent] : rows_[first].line;
      std::string who = rej.agent ? "agent '" + names_[*rej.agent - 1] + "': " : "frame: ";
      report.error(name_, line, who + rej.detail + " (" + std::string(core::reject_reason_name(rej.reason)) + ")");
      report.rejected.add(rej.reason);
    }
    // A frame every agent of which was refused (each reported above) is no frame to replay.
    if (v.frame_accepted && !frame.agents.empty()) scene.frames.push_back(std::move(frame));
  }
  return scene;
}

}  // namespace roadcast::data

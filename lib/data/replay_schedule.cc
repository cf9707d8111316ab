#include "data/replay_schedule.h"

#include <algorithm>
#include <stdexcept>

namespace roadcast::data {

ReplaySchedule::ReplaySchedule(std::vector<Source> sources, bool loop) : loop_(loop) {
  for (const Source& s : sources) {
    if (s.scene == nullptr || s.scene->frames.empty()) throw std::invalid_argument("a replayed scene without frames");
    positions_.push_back({s});
  }
}

std::optional<ReplaySchedule::Due> ReplaySchedule::next() {
  for (int pass = 0; pass < 2; ++pass) {
    Position* earliest = nullptr;
    std::int64_t earliest_ns = 0;
    for (Position& p : positions_) {
      if (p.next >= p.source.scene->frames.size()) continue;
      const std::int64_t t = p.source.scene->frames[p.next].stamp_ns - p.source.origin_ns;
      if (earliest == nullptr || t < earliest_ns) {
        earliest = &p;
        earliest_ns = t;
      }
    }
    if (earliest != nullptr) {
      Due due;
      due.source = static_cast<std::size_t>(earliest - positions_.data());
      due.frame = &earliest->source.scene->frames[earliest->next++];
      due.at_ns = loops_elapsed_ns_ + earliest_ns;
      due.loop_offset_ns = earliest->loop_offset_ns;
      return due;
    }
    if (!loop_ || positions_.empty()) return std::nullopt;
    std::int64_t longest = 0;
    for (Position& p : positions_) {
      const core::Scene& scene = *p.source.scene;
      const std::int64_t span = scene.frames.back().stamp_ns - p.source.origin_ns + scene.step_ns;
      longest = std::max(longest, span);
      p.loop_offset_ns += span;
      p.next = 0;
    }
    loops_elapsed_ns_ += longest;
  }
  return std::nullopt;
}

}  // namespace roadcast::data

// When roadcast-replay plays each frame of several scenes at once. Every scene starts at t = 0 and
// a frame is due at its stamp less its scene's origin (a dataset's scenes: each its own first
// stamp, so all start together; an MCAP recording's sources: the recording's first stamp, so
// they keep their offsets). Looping, every scene starts again once the longest has ended, and
// each scene's stamps move on by its own span (its last frame less its origin, plus a step), so
// that a source's stamps keep rising.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/scene.h"

namespace roadcast::data {

class ReplaySchedule {
 public:
  struct Source {
    const core::Scene* scene = nullptr;  // at least one frame
    std::int64_t origin_ns = 0;          // its time 0, on its stamps' clock
  };
  struct Due {
    std::size_t source = 0;  // index into the sources given
    const core::Frame* frame = nullptr;
    std::int64_t at_ns = 0;           // since the start of the replay, over every loop so far
    std::int64_t loop_offset_ns = 0;  // added to the frame's recorded stamp on this loop
  };

  ReplaySchedule(std::vector<Source> sources, bool loop);
  // The frame due next, earliest first (ties: the first source given); nullopt once every scene
  // is played and not looping.
  std::optional<Due> next();

 private:
  struct Position {
    Source source;
    std::size_t next = 0;  // its next frame
    std::int64_t loop_offset_ns = 0;
  };
  std::vector<Position> positions_;
  bool loop_;
  std::int64_t loops_elapsed_ns_ = 0;  // the time the loops before this one took
};

}  // namespace roadcast::data

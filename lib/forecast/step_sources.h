// Where a model's steps fall among a source's samples: a history sampled at any rate, read on the
// fixed step a model was trained on. Shared by stream 1 (positions of a track) and stream 2
// (an agent's spectral coordinates over a source's graphs).
#pragma once

#include <algorithm>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/stamp.h"

namespace roadcast::forecast {

// The value at one step: (1 - weight) x sample `before` + weight x sample `after`; a sample read
// as it is has before == after and weight 0.
struct StepSource {
  std::size_t before = 0;
  std::size_t after = 0;
  double weight = 0.0;
};

// For the times last - j * step_ns, j = steps-1 .. 0 (oldest first), among `count` samples whose
// increasing stamps stamp_at(i) gives (the last at `last`): the sample nearest the time when one
// lies within a quarter step (a history recorded on the step is read exactly as recorded, as in
// training), else the two samples around it, weighted linearly. nullopt when the samples do not
// reach back to the oldest time, to within a quarter step.
template <typename StampAt>
std::optional<std::vector<StepSource>> step_sources(std::size_t count, StampAt&& stamp_at, int steps, std::int64_t step_ns) {
  if (count == 0 || steps < 1 || step_ns <= 0) return std::nullopt;
  std::vector<StepSource> out(static_cast<std::size_t>(steps));
  const std::int64_t last_ns = stamp_at(count - 1);
  std::size_t after = count - 1;  // the first sample at or after the wanted time; moves backwards only
  for (int j = 0; j < steps; ++j) {
    const __int128 want = static_cast<__int128>(last_ns) - static_cast<__int128>(j) * step_ns;
    if (want < -core::kStampMax) return std::nullopt;  // before any stamp: the samples cannot reach back
    const auto want_ns = static_cast<std::int64_t>(want);
    while (after > 0 && stamp_at(after - 1) >= want_ns) --after;
    const std::int64_t to_after = core::stamp_diff_ns(stamp_at(after), want_ns);
    StepSource& s = out[static_cast<std::size_t>(steps - 1 - j)];
    s.before = s.after = after;
    if (after == 0) {  // the first sample, at or after the wanted time
      if (to_after > step_ns / 4) return std::nullopt;
      continue;
    }
    const std::int64_t to_before = core::stamp_diff_ns(want_ns, stamp_at(after - 1));
    if (std::min(to_after, to_before) <= step_ns / 4) {
      if (to_before <= to_after) s.before = s.after = after - 1;  // ties to the earlier, as recorded grids read
    } else {
      s.before = after - 1;
      s.weight = static_cast<double>(to_before) / static_cast<double>(core::stamp_diff_ns(stamp_at(after), stamp_at(after - 1)));
    }
  }
  return out;
}

}  // namespace roadcast::forecast

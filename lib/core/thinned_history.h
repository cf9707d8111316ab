// A history of samples that covers a span of time with a bounded count whatever the source's
// rate: consecutive samples at least min_spacing apart, except the newest, which is always the
// latest sample. At most span / min_spacing + 3 samples, at 2 Hz or at 2 kHz.
#pragma once

#include <cstdint>
#include <deque>
#include <utility>

#include "core/stamp.h"

namespace roadcast::core {

// Appends `sample` (its stamp after the newest's) and drops what is no longer needed: the
// previous newest when it lies within min_spacing_ns of the one before it, and the oldest while
// the next one already reaches back span_ns (so the whole span stays covered).
template <typename Sample, typename StampOf>
void append_thinned(std::deque<Sample>& history, Sample sample, std::int64_t span_ns, std::int64_t min_spacing_ns, StampOf&& stamp_of) {
  const std::size_t n = history.size();
  if (n >= 2 && stamp_diff_ns(stamp_of(history[n - 1]), stamp_of(history[n - 2])) < min_spacing_ns) history.pop_back();
  history.push_back(std::move(sample));
  const std::int64_t newest = stamp_of(history.back());
  while (history.size() >= 2 && stamp_diff_ns(newest, stamp_of(history[1])) >= span_ns) history.pop_front();
}

}  // namespace roadcast::core

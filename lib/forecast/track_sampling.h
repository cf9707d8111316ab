// A track's positions on a fixed step: what a model trained on a dataset's grid observes, whatever
// rate the live source publishes at.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>

#include <Eigen/Core>

#include "forecast/agent_history.h"

namespace roadcast::forecast {

// The positions at last stamp - j * step_ns for j = steps-1 .. 0 (oldest first, 2 x steps), each
// the sample nearest to its time. nullopt when the track does not reach back that far or a time
// has no sample within a quarter step (a gap, or a source slower than the step).
std::optional<Eigen::Matrix2Xd> positions_on_step(const std::deque<TrackSample>& track, int steps, std::int64_t step_ns);

}  // namespace roadcast::forecast

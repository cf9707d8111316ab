// A track's positions on a fixed step: what a model trained on a dataset's grid observes, whatever
// rate the live source publishes at.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>

#include <Eigen/Core>

#include "forecast/agent_history.h"

namespace roadcast::forecast {

// The positions at last stamp - j * step_ns for j = steps-1 .. 0 (oldest first, 2 x steps), read
// as forecast::step_sources places them: the nearest sample within a quarter step, else linear
// between the samples around the time (a source at another rate, or a lost frame). nullopt when
// the track does not reach back that far.
std::optional<Eigen::Matrix2Xd> positions_on_step(const Track& track, int steps, std::int64_t step_ns);
// The same over as many of the steps as the track reaches back to, the older ones NaN (a
// neighbour seen for less time than the agent observed).
Eigen::Matrix2Xd reached_positions_on_step(const Track& track, int steps, std::int64_t step_ns);

}  // namespace roadcast::forecast

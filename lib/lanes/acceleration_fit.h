// An agent's acceleration along its heading, from its track: a least-squares parabola in time
// through its last `steps` + 1 positions, shrunk toward none by the fit's own uncertainty. The
// residuals of the fit say how noisy the track is, and so how uncertain the parabola's curvature;
// against a prior of prior_sigma_mps2 the estimate is a * prior^2 / (prior^2 + var(a)). A smooth
// track keeps its acceleration; a noisy one's, mostly its noise, is dropped (a difference of two
// chords' speeds takes it whole: docs/map-based.md measures both).
#pragma once

#include <cstddef>

#include "forecast/agent_history.h"
#include "map/polyline.h"

namespace roadcast::lanes {

// `velocity`: the agent's, whose direction the acceleration is taken along. 0 with fewer than 3
// steps, a shorter track, samples at one stamp, or no velocity.
double fitted_acceleration_mps2(const forecast::Track& track, std::size_t steps, const map::Point2& velocity_mps, double prior_sigma_mps2);

}  // namespace roadcast::lanes

// A load case frame by frame, as CSV: one line per scored source frame with its sequence number,
// its source stamp and, for each topic, when the load test had it whole (ms after the stamp; empty
// when it never did). The summary's p99 is a handful of frames: this shows what each of them
// waited on (a late input on every topic at once is the machine; a late output alone is its stage).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "loadtest/frame_arrivals.h"

namespace roadcast::loadtest {

std::string frame_timeline_csv(const std::vector<const FrameArrivals*>& topics, std::uint64_t first, std::uint64_t last);

}  // namespace roadcast::loadtest

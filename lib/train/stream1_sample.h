// A training or validation sample of stream 1: a window observed in its agent frame, and the
// window's future positions in the same frame (for the loss only; scoring is done in the world
// frame against the windows as recorded, by lib/eval).
#pragma once

#include <functional>
#include <vector>

#include "data/trajectory_window.h"
#include "inference/stream1_features.h"
#include "inference/stream1_lanes.h"
#include "inference/stream1_model.h"

namespace roadcast::train {

struct Stream1Sample {
  inference::Stream1Observation observation;
  Eigen::Matrix2Xd target_m;  // 2 x predicted_steps, agent frame
  // Spectral-cluster regularization targets (cluster_targets.h), agent frame; empty without.
  Eigen::Matrix2Xd cluster_centre_m{};
  Eigen::Matrix2Xd cluster_spread_m{};
  std::vector<bool> cluster_valid{};  // per step: the agent's cluster has two agents or more
};

// The lanes of a window's recording (null where it has no map), for a geometry with lanes.
using WindowLanes = std::function<const inference::Stream1Lanes*(const data::TrajectoryWindow&)>;

// Windows must have the geometry's observed and predicted widths (std::invalid_argument if not);
// their neighbours give the graph context of a geometry with neighbour slots, and `lanes` (when
// given) their lanes; without, the lanes stay zeros.
std::vector<Stream1Sample> make_stream1_samples(const std::vector<data::TrajectoryWindow>& windows,
                                                const inference::Stream1Geometry& geometry, const WindowLanes& lanes = {});

// Stream 1's normalization fitted to the training samples: each input feature's mean and spread (a
// constant feature keeps spread 1), the output scale, the RMS of the targets' offsets from the
// constant-velocity reference, and the lanes' scale (each path point's RMS, x and y alike, no
// offset). Throws std::invalid_argument on no samples.
inference::Stream1Normalization fit_normalization(const std::vector<Stream1Sample>& samples, const inference::Stream1Geometry& geometry);

// The sample with every neighbour slot empty, as if the agent had been alone.
Stream1Sample without_neighbours(const Stream1Sample& sample, const inference::Stream1Geometry& geometry);

// The sample of the window mirrored across the agent's heading (left and right swapped: every
// agent-frame y negated, the lanes' too), which is what observing the mirrored track gives. Training data only:
// its frame stays the original's, so it maps nothing back to a world.
Stream1Sample mirrored(const Stream1Sample& sample, const inference::Stream1Geometry& geometry);

}  // namespace roadcast::train

// Stream 1's training and validation samples as arrays, for a trainer outside RoadCast (the
// PyTorch yardstick, tools/train/stream1_yardstick.py) to train the same network on the same
// inputs and windows. Into a folder, per split ("train", "validation"), as .npy float32:
//   <split>_inputs.npy    N x encoder_steps x input_size: the network's inputs, not normalized
//   <split>_velocity.npy  N x 2: the constant-velocity reference's velocity, agent frame, m/s
//   <split>_targets.npy   N x predicted_steps x 2: the future positions, agent frame, metres
//   <split>_lanes.npy     N x lane_input_size: the lanes, not normalized (a model with lanes only)
// and model.rcmodel: the untrained model of the task, with its architecture and the normalization
// fitted to the training samples, which the other trainer fills with its weights. The training
// split holds its mirrored samples as the task does.
#pragma once

#include <cstddef>
#include <string>

#include "model.pb.h"
#include "train/stream1_sample.h"

namespace roadcast::train {

struct ExportedSamples {
  std::size_t train = 0, validation = 0;
};

// Creates the folder if needed; throws std::runtime_error naming the file it cannot write.
ExportedSamples export_stream1_samples(const std::vector<Stream1Sample>& train, const std::vector<Stream1Sample>& validation,
                                       const inference::Stream1Geometry& geometry, const model::ModelFile& untrained,
                                       const std::string& folder);

}  // namespace roadcast::train

// From a TrainConfig of stream BEHAVIOR to a ready training task: the synthetic scenes of the
// selection at their own density and at behavior.dense_density_per_km_lane, each agent's
// features at every sample_stride-th frame labelled by its driver's style.
#pragma once

#include "data/dataset_selection.h"
#include "train/training_setup.h"

namespace roadcast::train {

// Throws std::runtime_error when the selection reads recordings (they have no styles) or gives
// no samples.
PreparedTraining prepare_behavior_training(const config::TrainConfig& config, const data::SelectedScenes& scenes);

}  // namespace roadcast::train

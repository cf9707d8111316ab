// The scenes a DatasetSelection names, split into train and test the same way for roadcast-train
// and roadcast-eval: recordings by key hash (data/scene_split.h), synthetic scenes by seed.
// Irregularly sampled recordings are set apart (never resampled), not mixed into either side.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "core/read_report.h"
#include "core/scene.h"
#include "data/driver_style.h"
#include "dataset_selection.pb.h"

namespace roadcast::data {

struct SelectedScenes {
  std::string dataset;     // what was read: "synthetic default" or the paths
  std::string split_rule;  // how train and test were told apart, for reports and model files
  std::vector<core::Scene> train;
  std::vector<core::Scene> validation;  // held out of the training side
  std::vector<core::Scene> test;
  std::vector<core::Scene> irregular_test;  // test-side irregular recordings, evaluated apart
  std::size_t irregular_train = 0;          // train-side irregular recordings, left out
  // Synthetic scenes only: each agent's true driver style, by scene name.
  std::map<std::string, std::map<core::AgentId, DriverStyle>> styles;
  core::ReadReport read;
  double step_s() const;  // the scenes' common step; throws when they differ
};

// Throws std::runtime_error when a path cannot be read or a side ends up empty.
SelectedScenes select_scenes(const config::DatasetSelection& selection);

}  // namespace roadcast::data

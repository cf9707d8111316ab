// The command-line flags with which roadcast-train and roadcast-eval override the DatasetSelection
// of their config: which recordings, their format, the window shape and a place left out.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "data/dataset_format.h"
#include "dataset_selection.pb.h"

namespace roadcast::tools {

struct DatasetOptions {
  std::vector<std::string> paths;
  std::string format, held_out_place;
  std::optional<int> observed, predicted, stride;

  void add_to(CLI::App& app) {
    app.add_option("--data", paths, "Recordings (files or folders; overrides the config's data.path); none: the synthetic generator");
    app.add_option("--format", format, "Dataset format instead of detection")->check(CLI::IsMember(data::dataset_format_names()));
    app.add_option("--observed", observed, "Observed steps per window (overrides the config)")->check(CLI::Range(2, 1000));
    app.add_option("--predicted", predicted, "Predicted steps per window (overrides the config)")->check(CLI::Range(1, 1000));
    app.add_option("--held-out-place", held_out_place,
                   "Leave this place out (INTERACTION's location folder): train on the other places' training side, test on "
                   "every recording of it (overrides the config's data.held_out_place)");
    app.add_option("--stride", stride, "Frames between an agent's successive windows (overrides the config)")->check(CLI::PositiveNumber);
  }

  void apply(config::DatasetSelection& selection) const {
    if (!paths.empty()) {
      selection.clear_path();
      for (const std::string& p : paths) selection.add_path(p);
    }
    if (!format.empty()) selection.set_format(format);
    if (observed) selection.set_observed_steps(*observed);
    if (predicted) selection.set_predicted_steps(*predicted);
    if (stride) selection.set_window_stride(*stride);
    if (!held_out_place.empty()) selection.set_held_out_place(held_out_place);
  }
};

}  // namespace roadcast::tools

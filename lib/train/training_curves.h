// The curves of a training run as SVG line charts (eval::svg_line_plot): the training loss and the
// validation loss against the optimizer step, and the validation errors in metres where the
// stream measures them, with the step of the model that was kept marked.
#pragma once

#include <string>
#include <vector>

#include "train/trainer.h"

namespace roadcast::train {

// loss_name: what the stream's loss is called ("nll", "mse"). best_step: the kept model's.
std::string loss_curve_plot(const std::vector<train::CurvePoint>& curve, const std::string& loss_name, int best_step);
// Empty when no point carries errors.
std::string error_curve_plot(const std::vector<train::CurvePoint>& curve, int best_step);

}  // namespace roadcast::train

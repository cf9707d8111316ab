#include "learned/stream1_inference.h"

namespace roadcast::learned {

Stream1Inference::Stream1Inference(const Stream1Model& model) : model_(model), network_(model.network()) {}

void Stream1Inference::run(const std::vector<const Stream1Observation*>& batch) {
  const Eigen::Index b = static_cast<Eigen::Index>(batch.size());
  const int steps_in = model_.geometry().observed_steps - 1;
  Eigen::Ref<Eigen::MatrixXf> x = network_.inputs(steps_in, b);
  for (Eigen::Index j = 0; j < b; ++j) {
    for (int t = 0; t < steps_in; ++t) model_.normalized_input(*batch[static_cast<std::size_t>(j)], t, x.col(t * b + j));
  }
  network_.run();
  for (int s = 0; s < network_.predicted_steps(); ++s) model_.raw_to_metres(network_.step_outputs(s), batch, s);
}

}  // namespace roadcast::learned

#include "train/stream1_sample_export.h"

#include <filesystem>

#include "nn/model_file.h"
#include "util/npy_file.h"

namespace roadcast::train {

namespace {

void export_split(const std::vector<Stream1Sample>& samples, const inference::Stream1Geometry& geometry, const std::string& prefix) {
  const std::size_t n = samples.size();
  const auto steps_in = static_cast<std::size_t>(inference::encoder_steps(geometry));
  const auto width = static_cast<std::size_t>(inference::stream1_input_size(geometry));
  const auto steps_out = static_cast<std::size_t>(geometry.predicted_steps);
  const auto lane_width = static_cast<std::size_t>(inference::lane_input_size(geometry));
  std::vector<float> inputs, velocity, targets, lanes;
  lanes.reserve(n * lane_width);
  inputs.reserve(n * steps_in * width);
  velocity.reserve(n * 2);
  targets.reserve(n * steps_out * 2);
  for (const Stream1Sample& s : samples) {
    const Eigen::MatrixXd& x = s.observation.inputs;  // width x steps_in
    for (Eigen::Index t = 0; t < x.cols(); ++t)
      for (Eigen::Index r = 0; r < x.rows(); ++r) inputs.push_back(static_cast<float>(x(r, t)));
    for (Eigen::Index r = 0; r < s.observation.lanes.size(); ++r) lanes.push_back(static_cast<float>(s.observation.lanes(r)));
    velocity.push_back(static_cast<float>(s.observation.velocity_mps.x()));
    velocity.push_back(static_cast<float>(s.observation.velocity_mps.y()));
    for (Eigen::Index t = 0; t < s.target_m.cols(); ++t) {
      targets.push_back(static_cast<float>(s.target_m(0, t)));
      targets.push_back(static_cast<float>(s.target_m(1, t)));
    }
  }
  util::write_npy_f32(prefix + "_inputs.npy", {n, steps_in, width}, inputs);
  util::write_npy_f32(prefix + "_velocity.npy", {n, 2}, velocity);
  util::write_npy_f32(prefix + "_targets.npy", {n, steps_out, 2}, targets);
  if (lane_width > 0) util::write_npy_f32(prefix + "_lanes.npy", {n, lane_width}, lanes);
}

}  // namespace

ExportedSamples export_stream1_samples(const std::vector<Stream1Sample>& train, const std::vector<Stream1Sample>& validation,
                                       const inference::Stream1Geometry& geometry, const model::ModelFile& untrained,
                                       const std::string& folder) {
  std::filesystem::create_directories(folder);
  export_split(train, geometry, folder + "/train");
  export_split(validation, geometry, folder + "/validation");
  nn::write_model_file(folder + "/model.rcmodel", untrained);
  return {train.size(), validation.size()};
}

}  // namespace roadcast::train

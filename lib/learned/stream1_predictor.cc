#include "learned/stream1_predictor.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "forecast/track_sampling.h"
#include "nn/gaussian_head.h"
#include "nn/softmax.h"

namespace roadcast::learned {

Stream1Predictor::Stream1Predictor(Stream1Model model, std::string model_id)
    : model_(std::move(model)), model_id_(std::move(model_id)), inference_(model_) {}

std::vector<std::optional<forecast::TrajectoryPrediction>> Stream1Predictor::predict(
    const std::vector<const std::deque<forecast::TrackSample>*>& tracks, const forecast::TrajectoryRequest& request) {
  const Stream1Geometry& g = model_.geometry();
  const std::int64_t step_ns = std::llround(g.step_s * 1e9);
  std::vector<std::optional<forecast::TrajectoryPrediction>> out(tracks.size());
  std::vector<Stream1Observation> observations;
  std::vector<std::size_t> rows;
  observations.reserve(tracks.size());
  for (std::size_t k = 0; k < tracks.size(); ++k) {
    if (auto positions = forecast::positions_on_step(*tracks[k], g.observed_steps, step_ns)) {
      observations.push_back(observe(*positions, g));
      rows.push_back(k);
    }
  }
  if (observations.empty()) return out;
  std::vector<const Stream1Observation*> batch;
  for (const Stream1Observation& o : observations) batch.push_back(&o);
  mode_order_.resize(model_.modes(), static_cast<Eigen::Index>(batch.size()));
  inference_.run(batch);
  const int steps = std::clamp(request.steps, 0, g.predicted_steps);
  const int K = model_.modes();
  const Eigen::MatrixXd p = nn::softmax(inference_.mode_logits().cast<double>());
  std::vector<int> order(static_cast<std::size_t>(K));
  for (std::size_t j = 0; j < rows.size(); ++j) {
    const Eigen::Index col = static_cast<Eigen::Index>(j);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return p(a, col) > p(b, col); });
    forecast::TrajectoryPrediction& prediction = out[rows[j]].emplace();
    prediction.method = model_id_;
    prediction.modes.resize(static_cast<std::size_t>(K));
    for (int rank = 0; rank < K; ++rank) {
      forecast::TrajectoryMode& mode = prediction.modes[static_cast<std::size_t>(rank)];
      mode.probability = p(order[static_cast<std::size_t>(rank)], col);
      mode.steps.resize(static_cast<std::size_t>(steps));
    }
    mode_order_.col(col) = Eigen::Map<const Eigen::VectorXi>(order.data(), K);
  }
  for (int s = 0; s < steps; ++s) {
    // sigma = exp and rho = tanh of the raw outputs (nn::gaussian_from_raw), over the whole step
    // at once in float: copied to a contiguous buffer first, Eigen vectorizes them end to end
    // (over a strided block, each column's remainder goes through scalar libm). Only the rows of
    // each are read.
    raw_ = inference_.step_outputs(s);
    const Eigen::MatrixXf& raw = raw_;
    exp_ = raw_.array().exp();
    tanh_ = raw_.array().tanh();
    for (std::size_t j = 0; j < rows.size(); ++j) {
      const Eigen::Index col = static_cast<Eigen::Index>(j);
      forecast::TrajectoryPrediction& prediction = *out[rows[j]];
      for (int rank = 0; rank < K; ++rank) {
        const Eigen::Index r = kGaussianOutputs * mode_order_(rank, col);
        const forecast::GaussianStep agent_frame{raw(r, col), raw(r + 1, col), exp_(r + 2, col), exp_(r + 3, col),
                                                 std::clamp(static_cast<double>(tanh_(r + 4, col)), -nn::kRhoLimit, nn::kRhoLimit)};
        prediction.modes[static_cast<std::size_t>(rank)].steps[static_cast<std::size_t>(s)] = observations[j].frame.to_world(agent_frame);
      }
    }
  }
  return out;
}

}  // namespace roadcast::learned

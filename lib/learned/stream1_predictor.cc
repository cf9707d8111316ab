#include "learned/stream1_predictor.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "forecast/agent_frame.h"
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
  const int served = request.modes > 0 ? std::min(K, request.modes) : K;  // the most likely ones
  const Eigen::MatrixXd p = nn::softmax(inference_.mode_logits().cast<double>());
  std::vector<int> order(static_cast<std::size_t>(K));
  for (std::size_t j = 0; j < rows.size(); ++j) {
    const Eigen::Index col = static_cast<Eigen::Index>(j);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return p(a, col) > p(b, col); });
    forecast::TrajectoryPrediction& prediction = out[rows[j]].emplace();
    prediction.method = model_id_;
    prediction.modes.resize(static_cast<std::size_t>(served));
    for (int rank = 0; rank < served; ++rank) {
      forecast::TrajectoryMode& mode = prediction.modes[static_cast<std::size_t>(rank)];
      mode.probability = p(order[static_cast<std::size_t>(rank)], col);
      mode.steps.resize(static_cast<std::size_t>(steps));
    }
    mode_order_.col(col) = Eigen::Map<const Eigen::VectorXi>(order.data(), K);
  }
  std::vector<forecast::AgentFrameTransform> frames;
  frames.reserve(observations.size());
  for (const Stream1Observation& o : observations) frames.push_back(o.frame);
  const forecast::AgentFrames world(frames);
  for (int s = 0; s < steps; ++s) {
    // One step of every agent: transposed, so that each output is a contiguous column of agents
    // and the rest (nn::gaussian_from_raw's exp and tanh in float, the frame mapping in double)
    // runs vectorized down the columns. The modes stay in the network's order until the copy out.
    outputs_ = inference_.step_outputs(s).transpose().array();
    for (int k = 0; k < K; ++k) {
      const Eigen::Index r = kGaussianOutputs * k;
      outputs_.middleCols(r + 2, 2) = outputs_.middleCols(r + 2, 2).exp();
      outputs_.col(r + 4) = outputs_.col(r + 4).tanh();
    }
    gaussians_ = outputs_.cast<double>();
    for (int k = 0; k < K; ++k) {
      gaussians_.col(kGaussianOutputs * k + 4) = gaussians_.col(kGaussianOutputs * k + 4).max(-nn::kRhoLimit).min(nn::kRhoLimit);
    }
    world.to_world(gaussians_);
    for (std::size_t j = 0; j < rows.size(); ++j) {
      const Eigen::Index row = static_cast<Eigen::Index>(j);
      forecast::TrajectoryPrediction& prediction = *out[rows[j]];
      for (int rank = 0; rank < served; ++rank) {
        const Eigen::Index c = kGaussianOutputs * mode_order_(rank, row);
        prediction.modes[static_cast<std::size_t>(rank)].steps[static_cast<std::size_t>(s)] = {
            gaussians_(row, c), gaussians_(row, c + 1), gaussians_(row, c + 2), gaussians_(row, c + 3), gaussians_(row, c + 4)};
      }
    }
  }
  return out;
}

}  // namespace roadcast::learned

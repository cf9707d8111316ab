#include "learned/stream1_predictor.h"

#include <algorithm>
#include <cmath>

#include "forecast/track_sampling.h"
#include "nn/gaussian_head.h"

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
  const Eigen::Ref<const Eigen::MatrixXf> raw = inference_.run(batch);
  const Eigen::Index b = static_cast<Eigen::Index>(batch.size());
  const int steps = std::clamp(request.steps, 0, g.predicted_steps);
  for (std::size_t j = 0; j < rows.size(); ++j) {
    forecast::TrajectoryPrediction& prediction = out[rows[j]].emplace();
    prediction.method = model_id_;
    std::vector<forecast::GaussianStep>& f = prediction.steps;
    f.reserve(static_cast<std::size_t>(steps));
    for (int s = 0; s < steps; ++s) {
      const nn::Gaussian2 a = nn::gaussian_from_raw(raw.col(s * b + static_cast<Eigen::Index>(j)).cast<double>());
      f.push_back(observations[j].frame.to_world(forecast::GaussianStep{a.mu_x, a.mu_y, a.sigma_x, a.sigma_y, a.rho}));
    }
  }
  return out;
}

}  // namespace roadcast::learned

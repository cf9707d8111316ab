#include "inference/stream1_predictor.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "core/stamp.h"
#include "forecast/agent_frame.h"
#include "forecast/track_sampling.h"
#include "inference/trajectory_predictor_factory.h"
#include "nn/gaussian_head.h"
#include "nn/softmax.h"

namespace roadcast::inference {

Stream1Predictor::Stream1Predictor(Stream1Model model, std::string model_id, std::shared_ptr<const lanes::MapLanes> map)
    : model_(std::move(model)), model_id_(std::move(model_id)), inference_(model_) {
  if (map && model_.reads_lanes()) lanes_.emplace(std::move(map), map_based_parameters(model_.lane_map_based()));
}

forecast::NeighbourReach stream1_neighbour_reach(const Stream1Geometry& g) {
  return {g.neighbours > 0 ? g.neighbour_radius_m : 0.0, static_cast<std::size_t>(g.neighbours)};
}

forecast::NeighbourReach Stream1Predictor::neighbour_reach() const { return stream1_neighbour_reach(model_.geometry()); }

namespace {

using Track = forecast::Track;

// The neighbours' positions on the agent's steps (two rows each, NaN where unseen); a neighbour
// whose track ends at another time than the agent's (to within a quarter step) is passed over.
// Each track is read on the steps once per call however many agents list it (`sampled`).
Eigen::MatrixXd neighbour_positions(const Track& track, const std::vector<const Track*>& neighbours, int steps, std::int64_t step_ns,
                                    std::unordered_map<const Track*, Eigen::Matrix2Xd>& sampled) {
  Eigen::MatrixXd out(2 * static_cast<Eigen::Index>(neighbours.size()), steps);
  Eigen::Index rows = 0;
  for (const Track* n : neighbours) {
    if (n->empty() || n == &track || core::stamp_distance_ns(n->back().stamp_ns, track.back().stamp_ns) > step_ns / 4) continue;
    auto [at, fresh] = sampled.try_emplace(n);
    if (fresh) at->second = forecast::reached_positions_on_step(*n, steps, step_ns);
    out.middleRows<2>(rows) = at->second;
    rows += 2;
  }
  out.conservativeResize(rows, steps);
  return out;
}

}  // namespace

std::vector<std::optional<forecast::TrajectoryPrediction>> Stream1Predictor::predict(const std::vector<const forecast::Track*>& tracks,
                                                                                     const forecast::TrajectoryRequest& request,
                                                                                     const forecast::NeighbourTracks& neighbours) {
  if (!neighbours.empty() && neighbours.size() != tracks.size()) {
    throw std::invalid_argument("stream 1: " + std::to_string(neighbours.size()) + " neighbour lists for " + std::to_string(tracks.size()) +
                                " tracks");
  }
  const Stream1Geometry& g = model_.geometry();
  const std::int64_t step_ns = core::seconds_to_ns(g.step_s);
  const bool context = g.neighbours > 0 && !neighbours.empty();
  std::vector<std::optional<forecast::TrajectoryPrediction>> out(tracks.size());
  std::vector<Stream1Observation> observations;
  std::vector<std::size_t> rows;
  std::unordered_map<const Track*, Eigen::Matrix2Xd> sampled;
  observations.reserve(tracks.size());
  for (std::size_t k = 0; k < tracks.size(); ++k) {
    if (auto positions = forecast::positions_on_step(*tracks[k], g.observed_steps, step_ns)) {
      observations.push_back(observe(
          *positions, g, context ? neighbour_positions(*tracks[k], neighbours[k], g.observed_steps, step_ns, sampled) : Eigen::MatrixXd()));
      if (lanes_) {
        const bool vehicle = request.classes.empty() || lanes::MapBasedPredictor::follows_lanes(request.classes[k]);
        lanes_->add_to(observations.back(), *positions, g, vehicle);
      }
      rows.push_back(k);
    }
  }
  const int S = g.predicted_steps;
  const int steps = std::clamp(request.steps, 0, S);
  const int K = model_.modes();
  const int served = request.modes > 0 ? std::min(K, request.modes) : K;  // the most likely ones
  std::vector<int> order(static_cast<std::size_t>(K));
  std::vector<const Stream1Observation*> batch;
  for (std::size_t first = 0; first < observations.size(); first += kAgentsPerPass) {
    const std::size_t count = std::min(kAgentsPerPass, observations.size() - first);
    batch.clear();
    for (std::size_t j = 0; j < count; ++j) batch.push_back(&observations[first + j]);
    inference_.run(batch);
    const Eigen::MatrixXd p = nn::softmax(inference_.mode_logits().cast<double>());
    for (std::size_t j = 0; j < count; ++j) {
      const Eigen::Index col = static_cast<Eigen::Index>(j);
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return p(a, col) > p(b, col); });
      Stream1Inference::Gaussians gaussians = inference_.gaussians(col);
      const forecast::AgentFrameTransform& frame = batch[j]->frame;
      frame.rotate_to_world(gaussians, static_cast<float>(nn::kRhoLimit));
      const double x0 = frame.origin_m().x(), y0 = frame.origin_m().y();
      forecast::TrajectoryPrediction& prediction = out[rows[first + j]].emplace();
      prediction.method = model_id_;
      prediction.modes.resize(static_cast<std::size_t>(served));
      for (int rank = 0; rank < served; ++rank) {
        const int m = order[static_cast<std::size_t>(rank)];
        forecast::TrajectoryMode& mode = prediction.modes[static_cast<std::size_t>(rank)];
        mode.probability = p(m, col);
        mode.steps = forecast::GaussianSteps(static_cast<std::size_t>(steps));
        // The network's columns are the mode's: five contiguous copies, the means moved to the world.
        const double offset[] = {x0, y0, 0.0, 0.0, 0.0};
        for (std::size_t c = 0; c < forecast::GaussianSteps::kColumns; ++c) {
          Eigen::Map<Eigen::ArrayXd>(mode.steps.column(static_cast<forecast::GaussianSteps::Column>(c)), steps) =
              gaussians.col(static_cast<Eigen::Index>(c)).segment(m * S, steps).cast<double>() + offset[c];
        }
      }
    }
  }
  return out;
}

}  // namespace roadcast::inference

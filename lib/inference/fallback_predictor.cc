#include "inference/fallback_predictor.h"

namespace roadcast::inference {

FallbackPredictor::FallbackPredictor(std::unique_ptr<forecast::TrajectoryPredictor> primary,
                                     std::unique_ptr<forecast::TrajectoryPredictor> fallback)
    : primary_(std::move(primary)), fallback_(std::move(fallback)) {}

std::string FallbackPredictor::method() const { return primary_->method() + " (" + fallback_->method() + " for short tracks)"; }

std::vector<std::optional<forecast::TrajectoryPrediction>> FallbackPredictor::predict(const std::vector<const forecast::Track*>& tracks,
                                                                                      const forecast::TrajectoryRequest& request,
                                                                                      const forecast::NeighbourTracks& neighbours) {
  auto out = primary_->predict(tracks, request, neighbours);
  std::vector<const forecast::Track*> rest;
  forecast::NeighbourTracks rest_neighbours;
  std::vector<std::size_t> rows;
  for (std::size_t k = 0; k < out.size(); ++k) {
    if (!out[k]) {
      rest.push_back(tracks[k]);
      if (!neighbours.empty()) rest_neighbours.push_back(neighbours[k]);
      rows.push_back(k);
    }
  }
  if (rest.empty()) return out;
  auto filled = fallback_->predict(rest, request, rest_neighbours);
  for (std::size_t j = 0; j < rows.size(); ++j) out[rows[j]] = std::move(filled[j]);
  return out;
}

}  // namespace roadcast::inference

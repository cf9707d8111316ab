// Training stream 2: mean squared error of the forecast spectral coordinates; validation the same.
#pragma once

#include <vector>

#include "data/trajectory_window.h"
#include "inference/stream2_model.h"
#include "train/scene_embeddings.h"
#include "train/training_task.h"

namespace roadcast::train {

// One sample per window: the window's agent's coordinates over its observed and future frames.
std::vector<inference::Stream2Sample> make_stream2_samples(const std::vector<data::TrajectoryWindow>& windows,
                                                           const std::map<std::string, SceneEmbeddings>& embeddings_by_scene);

class Stream2Task : public TrainingTask {
 public:
  Stream2Task(inference::Stream2Model model, std::vector<inference::Stream2Sample> train, std::vector<inference::Stream2Sample> validation);

  std::size_t train_size() const override { return train_.size(); }
  std::vector<nn::Parameter*> parameters() override { return model_.parameters(); }
  double train_loss(const std::vector<std::size_t>& batch, bool warm_up, bool backward) override;
  ValidationScore validate() override { return {mean_squared_error(validation_), {}}; }
  model::ModelFile to_file() override { return model_.to_file(); }
  void restore(const model::ModelFile& file) override;

  // Mean over samples, steps and coordinates of the squared error, in batches, no gradients.
  double mean_squared_error(const std::vector<inference::Stream2Sample>& samples);
  // The same for the persistence forecast: the baseline stream 2 must beat.
  static double persistence_squared_error(const std::vector<inference::Stream2Sample>& samples);

 private:
  double loss(const std::vector<const inference::Stream2Sample*>& batch, bool backward);

  inference::Stream2Model model_;
  std::vector<inference::Stream2Sample> train_;
  std::vector<inference::Stream2Sample> validation_;
};

}  // namespace roadcast::train

#include "train/stream2_task.h"

#include <limits>
#include <stdexcept>

#include "nn/gaussian_head.h"
#include "nn/model_file.h"

namespace roadcast::train {

std::vector<inference::Stream2Sample> make_stream2_samples(const std::vector<data::TrajectoryWindow>& windows,
                                                           const std::map<std::string, SceneEmbeddings>& embeddings_by_scene) {
  std::vector<inference::Stream2Sample> out;
  out.reserve(windows.size());
  for (const data::TrajectoryWindow& w : windows) {
    const auto scene = embeddings_by_scene.find(w.scene);
    if (scene == embeddings_by_scene.end()) throw std::invalid_argument("stream 2 sample: no embeddings of scene " + w.scene);
    const Eigen::Index obs = w.observed_m.cols(), pred = w.future_m.cols();
    inference::Stream2Sample s;
    for (Eigen::Index t = 0; t < obs + pred; ++t) {
      const Eigen::VectorXd& e = scene->second.at(w.first_index + t).at(w.agent);
      if (t == 0) {
        s.observed.resize(e.size(), obs);
        s.future.resize(e.size(), pred);
      }
      (t < obs ? s.observed.col(t) : s.future.col(t - obs)) = e;
    }
    out.push_back(std::move(s));
  }
  return out;
}

Stream2Task::Stream2Task(inference::Stream2Model model, std::vector<inference::Stream2Sample> train,
                         std::vector<inference::Stream2Sample> validation)
    : model_(std::move(model)), train_(std::move(train)), validation_(std::move(validation)) {}

double Stream2Task::train_loss(const std::vector<std::size_t>& batch, bool, bool backward) {
  std::vector<const inference::Stream2Sample*> samples;
  for (std::size_t k : batch) samples.push_back(&train_[k]);
  return loss(samples, backward);
}

void Stream2Task::restore(const model::ModelFile& file) {
  const inference::Stream2Model restored = inference::Stream2Model::from_file(file);
  if (restored.k() != model_.k() || restored.hidden_size() != model_.hidden_size() ||
      restored.predicted_steps() != model_.predicted_steps() || restored.observed_steps() != model_.observed_steps()) {
    throw std::runtime_error("resume: the checkpoint is of another architecture than this training config");
  }
  // Into the parameters in place: the optimizer holds their addresses.
  nn::restore_parameters(file, model_.parameters());
}

double Stream2Task::loss(const std::vector<const inference::Stream2Sample*>& batch, bool backward) {
  std::vector<const Eigen::MatrixXd*> observed;
  for (const inference::Stream2Sample* s : batch) observed.push_back(&s->observed);
  const std::vector<Eigen::MatrixXd> out = model_.forward(observed);
  const int steps = model_.predicted_steps();
  std::vector<Eigen::MatrixXd> d_out(out.size());
  double total = 0;
  Eigen::MatrixXd target(model_.k(), static_cast<Eigen::Index>(batch.size()));
  for (int s = 0; s < steps; ++s) {
    for (std::size_t j = 0; j < batch.size(); ++j) target.col(static_cast<Eigen::Index>(j)) = batch[j]->future.col(s);
    total += nn::mse(out[static_cast<std::size_t>(s)], target, d_out[static_cast<std::size_t>(s)]) / steps;
    d_out[static_cast<std::size_t>(s)] /= steps;
  }
  if (backward) model_.backward(d_out);
  return total;
}

double Stream2Task::mean_squared_error(const std::vector<inference::Stream2Sample>& samples) {
  return batched_mean(samples, [this](const std::vector<const inference::Stream2Sample*>& b) { return loss(b, false); });
}

double Stream2Task::persistence_squared_error(const std::vector<inference::Stream2Sample>& samples) {
  if (samples.empty()) return std::numeric_limits<double>::quiet_NaN();
  double total = 0, count = 0;
  for (const inference::Stream2Sample& s : samples) {
    const Eigen::VectorXd last = s.observed.col(s.observed.cols() - 1);
    total += (s.future.colwise() - last).squaredNorm();
    count += static_cast<double>(s.future.size());
  }
  return total / count;
}

}  // namespace roadcast::train

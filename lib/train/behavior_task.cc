#include "train/behavior_task.h"

#include <algorithm>
#include <stdexcept>

#include "behavior/behavior_features.h"
#include "behavior/confusion_matrix.h"
#include "nn/model_file.h"
#include "nn/softmax.h"

namespace roadcast::train {
namespace {

Eigen::MatrixXd feature_matrix(const std::vector<const BehaviorSample*>& batch) {
  Eigen::MatrixXd x(static_cast<Eigen::Index>(behavior::kBehaviorFeatureCount), static_cast<Eigen::Index>(batch.size()));
  for (std::size_t j = 0; j < batch.size(); ++j) x.col(static_cast<Eigen::Index>(j)) = batch[j]->features;
  return x;
}

}  // namespace

inference::FeatureScaling feature_scaling(const std::vector<BehaviorSample>& samples) {
  if (samples.empty()) throw std::invalid_argument("behavior features: no samples to scale by");
  const auto n = static_cast<Eigen::Index>(behavior::kBehaviorFeatureCount);
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(n), square = Eigen::VectorXd::Zero(n);
  for (const BehaviorSample& s : samples) sum += s.features, square += s.features.cwiseAbs2();
  const double count = static_cast<double>(samples.size());
  inference::FeatureScaling scaling{sum / count, {}};
  scaling.std = (square / count - scaling.mean.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!(scaling.std(i) > 1e-9)) scaling.std(i) = 1.0;
  }
  return scaling;
}

BehaviorTask::BehaviorTask(inference::BehaviorClassifierModel model, std::vector<BehaviorSample> train,
                           std::vector<BehaviorSample> validation)
    : model_(std::move(model)),
      train_(std::move(train)),
      validation_(std::move(validation)),
      class_weights_(behavior::kBehaviorClassCount, 0.0) {
  if (train_.empty()) throw std::invalid_argument("behavior training: no training samples");
  std::vector<double> count(behavior::kBehaviorClassCount, 0.0);
  for (const BehaviorSample& s : train_) {
    const auto c = static_cast<std::size_t>(s.truth);
    if (c >= count.size()) throw std::invalid_argument("behavior training: a sample without a known truth");
    ++count[c];
  }
  const double present = static_cast<double>(std::count_if(count.begin(), count.end(), [](double c) { return c > 0; }));
  for (std::size_t c = 0; c < count.size(); ++c) {
    if (count[c] > 0) class_weights_[c] = static_cast<double>(train_.size()) / (present * count[c]);
  }
}

double BehaviorTask::loss(const std::vector<const BehaviorSample*>& batch, bool backward) {
  return loss_of(model_.forward(feature_matrix(batch)), batch, backward);
}

double BehaviorTask::loss_of(const Eigen::MatrixXd& logits, const std::vector<const BehaviorSample*>& batch, bool backward) {
  std::vector<int> labels;
  labels.reserve(batch.size());
  for (const BehaviorSample* s : batch) labels.push_back(static_cast<int>(s->truth));
  Eigen::MatrixXd d_logits;
  const double l = nn::cross_entropy(logits, labels, d_logits, class_weights_);
  if (backward) model_.backward(d_logits);
  return l;
}

double BehaviorTask::train_loss(const std::vector<std::size_t>& batch, bool, bool backward) {
  std::vector<const BehaviorSample*> samples;
  samples.reserve(batch.size());
  for (std::size_t k : batch) samples.push_back(&train_[k]);
  return loss(samples, backward);
}

ValidationScore BehaviorTask::validate() {
  ValidationScore score;
  if (validation_.empty()) return score;
  // One network pass per batch for both the loss and the labels.
  double total = 0;
  behavior::ConfusionMatrix m;
  for_each_batch(validation_, [&](const std::vector<const BehaviorSample*>& batch) {
    const Eigen::MatrixXd logits = model_.forward(feature_matrix(batch));
    total += loss_of(logits, batch, false) * static_cast<double>(batch.size());
    const Eigen::MatrixXd p = nn::softmax(logits);
    for (std::size_t j = 0; j < batch.size(); ++j) m.add(batch[j]->truth, inference::most_likely(p.col(static_cast<Eigen::Index>(j))));
  });
  score.loss = total / static_cast<double>(validation_.size());
  score.errors["weighted_error"] = 1.0 - m.weighted_accuracy();
  return score;
}

void BehaviorTask::restore(const model::ModelFile& file) {
  const inference::BehaviorClassifierModel restored = inference::BehaviorClassifierModel::from_file(file);
  if (restored.hidden_size() != model_.hidden_size() || restored.observed_steps() != model_.observed_steps()) {
    throw std::runtime_error("resume: the checkpoint is of another architecture than this training config");
  }
  nn::restore_parameters(file, model_.parameters());
}

}  // namespace roadcast::train
